using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields.Expressions;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Reads a field's "velocity" (the moving medium of the Gordon transport) into <see cref="MediumVelocityDesc"/>.</summary>
internal static class VelocityReader
{
    private static readonly MediumVelocityKind[] Kinds =
        [MediumVelocityKind.Uniform, MediumVelocityKind.RigidRotation, MediumVelocityKind.Vortex, MediumVelocityKind.Expression];
    private static readonly string[] Xyz = ["x", "y", "z"];

    public static MediumVelocityDesc? Read(ObjectReader? v)
    {
        if (v is null) return null;
        var defaults = new MediumVelocityDesc();
        MediumVelocityKind kind = v.Enum("kind", "velocity kind", Kinds) ?? defaults.Kind;
        Double3 velocity = v.Vec3("v", NumberRule.Any, "[0.5, 0, 0]") ?? defaults.Velocity;
        if (kind == MediumVelocityKind.Uniform && !(velocity.Length() < 1))
            v.Error("v", $"the medium speed |v| = {velocity.Length()} is not below c = 1", "velocities are in units of c: use |v| < 1");
        return new MediumVelocityDesc
        {
            Kind = kind,
            Velocity = velocity,
            AngularVelocity = v.Vec3("omega", NumberRule.Any, "[0, 0, 0.1]") ?? defaults.AngularVelocity,
            Center = v.Vec3("center", NumberRule.Any, "[0, 0, 0]"),
            Axis = v.Direction("axis", "[0, 0, 1]") ?? defaults.Axis,
            Circulation = v.Number("circulation") ?? defaults.Circulation,
            CoreRadius = v.Number("coreRadius", NumberRule.Positive) ?? defaults.CoreRadius,
            Components = Components(v, kind),
        };
    }

    private static IReadOnlyList<string>? Components(ObjectReader v, MediumVelocityKind kind)
    {
        IReadOnlyList<JsonNode>? items = v.Array("components", "[\"0.1*y\", \"-0.1*x\", \"0\"]");
        if (kind != MediumVelocityKind.Expression)
        {
            if (items is not null) v.Error("components", "'components' is used only when \"kind\" is \"Expression\"", "add \"kind\": \"Expression\" or remove 'components'");
            return null;
        }
        if (items is null)
        {
            v.Error("kind", "an Expression velocity needs 'components'", "give three formulas v_x, v_y, v_z over world x, y, z");
            return null;
        }
        if (items.Count != 3)
        {
            v.Error("components", $"'components' has {items.Count} formulas, not 3", "give v_x, v_y, v_z in this order");
            return null;
        }
        var list = new List<string>(3);
        foreach (JsonNode item in items)
        {
            if (item.Kind == JsonKind.Number) { list.Add(item.Text); continue; }
            if (JsonValueReader.String(item, v.Diagnostics) is not { } text) return null;
            try { ExpressionCompiler.Compile(text, Xyz); }
            catch (ExpressionException e)
            {
                v.Diagnostics.Error(item, $"velocity component '{text}' does not parse: {e.Message}", "use variables x, y, z and + − * / ^ and functions");
                return null;
            }
            list.Add(text);
        }
        return list;
    }
}
