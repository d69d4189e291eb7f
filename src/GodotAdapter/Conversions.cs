using Godot;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Godot;
#if REAL_T_IS_DOUBLE
using real_t = System.Double;
#else
using real_t = System.Single;
#endif

namespace XPrimeRay.GodotAdapter;

/// <summary>
/// Godot math types ↔ core types, as pure functions. Godot's <c>real_t</c> is float in standard builds
/// (double in "double precision" builds); the core is double throughout, so values widen on the way in
/// and round to real_t on the way out. Both Basis and Affine3 store rows, so elements map one to one.
/// </summary>
public static class Conversions
{
    public static Double3 ToDouble3(Vector3 v) => new(v.X, v.Y, v.Z);

    public static Vector3 ToVector3(Double3 v) => new((real_t)v.X, (real_t)v.Y, (real_t)v.Z);

    /// <summary>The linear part of an Affine3 (no translation).</summary>
    public static Affine3 ToAffine3(Basis b) => new(
        b.Row0.X, b.Row0.Y, b.Row0.Z,
        b.Row1.X, b.Row1.Y, b.Row1.Z,
        b.Row2.X, b.Row2.Y, b.Row2.Z, default);

    public static Affine3 ToAffine3(Transform3D t)
    {
        Basis b = t.Basis;
        return new(b.Row0.X, b.Row0.Y, b.Row0.Z, b.Row1.X, b.Row1.Y, b.Row1.Z, b.Row2.X, b.Row2.Y, b.Row2.Z, ToDouble3(t.Origin));
    }

    public static Basis ToBasis(Affine3 a)
    {
        var b = new Basis();
        b.Row0 = new Vector3((real_t)a.M00, (real_t)a.M01, (real_t)a.M02);
        b.Row1 = new Vector3((real_t)a.M10, (real_t)a.M11, (real_t)a.M12);
        b.Row2 = new Vector3((real_t)a.M20, (real_t)a.M21, (real_t)a.M22);
        return b;
    }

    public static Transform3D ToTransform3D(Affine3 a) => new(ToBasis(a), ToVector3(a.T));

    /// <summary>Colour as stored by Godot (sRGB-encoded for albedo, light and background colours).</summary>
    public static GodotColor ToGodotColor(Color c) => new(c.R, c.G, c.B, c.A);

    public static GodotVector2 ToGodotVector2(Vector2 v) => new(v.X, v.Y);

    /// <summary>x, y, z per vector, as the core's mesh arrays take them.</summary>
    public static float[] ToFloats(Vector3[] v)
    {
        float[] r = new float[3 * v.Length];
        for (int i = 0; i < v.Length; i++) { r[3 * i] = (float)v[i].X; r[3 * i + 1] = (float)v[i].Y; r[3 * i + 2] = (float)v[i].Z; }
        return r;
    }

    /// <summary>u, v per vector.</summary>
    public static float[] ToFloats(Vector2[] v)
    {
        float[] r = new float[2 * v.Length];
        for (int i = 0; i < v.Length; i++) { r[2 * i] = (float)v[i].X; r[2 * i + 1] = (float)v[i].Y; }
        return r;
    }
}
