using System;
using System.Reflection;
using ILGPU;
using ILGPU.Backends.PTX;
using ILGPU.IR.Intrinsics;
using ILGPU.IR.Values;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.GpuBackend.Devices;

/// <summary>
/// Redirects, for the PTX backend only, the double-precision library functions that PTX has no instruction for (and that
/// ILGPU would otherwise take from NVIDIA libdevice) to <see cref="DeviceMath"/>'s plain-arithmetic routines. The physics
/// keeps calling <see cref="System.Math"/>: the CPU (and ILGPU's CPU accelerator) run exactly the bytes they ran before, a
/// CUDA device runs the documented routines.
/// </summary>
public static class DeviceMathIntrinsics
{
    // ILGPU 1.5.3 keeps the builder's manager internal (its own algorithms library registers through it the same way).
    private static readonly PropertyInfo Manager = typeof(Context.Builder).GetProperty("IntrinsicManager", BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic)
        ?? throw new MissingMemberException("ILGPU's Context.Builder.IntrinsicManager (ILGPU 1.5.3 internal API) was not found");

    /// <summary>Registers the redirects on <paramref name="builder"/> and returns it.</summary>
    public static Context.Builder Register(Context.Builder builder)
    {
        var m = (IntrinsicImplementationManager)Manager.GetValue(builder)!;
        m.RegisterUnaryArithmetic(UnaryArithmeticKind.ExpF, BasicValueType.Float64, Redirect(nameof(DeviceMath.Exp)));
        m.RegisterUnaryArithmetic(UnaryArithmeticKind.LogF, BasicValueType.Float64, Redirect(nameof(DeviceMath.Log)));
        m.RegisterBinaryArithmetic(BinaryArithmeticKind.PowF, BasicValueType.Float64, Redirect(nameof(DeviceMath.Pow)));
        m.RegisterUnaryArithmetic(UnaryArithmeticKind.SinF, BasicValueType.Float64, Redirect(nameof(DeviceMath.Sin)));
        m.RegisterUnaryArithmetic(UnaryArithmeticKind.CosF, BasicValueType.Float64, Redirect(nameof(DeviceMath.Cos)));
        m.RegisterUnaryArithmetic(UnaryArithmeticKind.AtanF, BasicValueType.Float64, Redirect(nameof(DeviceMath.Atan)));
        m.RegisterUnaryArithmetic(UnaryArithmeticKind.AsinF, BasicValueType.Float64, Redirect(nameof(DeviceMath.Asin)));
        m.RegisterUnaryArithmetic(UnaryArithmeticKind.AcosF, BasicValueType.Float64, Redirect(nameof(DeviceMath.Acos)));
        m.RegisterBinaryArithmetic(BinaryArithmeticKind.Atan2F, BasicValueType.Float64, Redirect(nameof(DeviceMath.Atan2)));
        return builder;
    }

    private static PTXIntrinsic Redirect(string method) => new(typeof(DeviceMath), method, IntrinsicImplementationMode.Redirect);
}
