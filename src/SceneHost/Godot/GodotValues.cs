using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// Typed reads of node and resource properties. Values are: <see cref="double"/> (every number),
/// <see cref="bool"/>, <see cref="string"/>, <see cref="Double3"/> (Vector3), <see cref="GodotVector2"/>,
/// <see cref="GodotColor"/>, <see cref="Affine3"/> (Transform3D), <see cref="GodotResource"/>,
/// <see cref="GodotNodePath"/>, lists, dictionaries and <see cref="GodotCall"/>. A value of the wrong shape
/// is reported through the <c>warn</c> callback and the default is used.
/// </summary>
public static class GodotValues
{
    public static double Number(IReadOnlyDictionary<string, object?> p, string key, double fallback, string owner, Action<string> warn) =>
        Read(p, key, fallback, owner, warn, v => v is double d && double.IsFinite(d) ? d : null, "a finite number");

    public static int Integer(IReadOnlyDictionary<string, object?> p, string key, int fallback, string owner, Action<string> warn) =>
        Read(p, key, fallback, owner, warn, v => v is double d && d == Math.Floor(d) && Math.Abs(d) <= int.MaxValue ? (int?)(int)d : null, "an integer");

    public static bool Flag(IReadOnlyDictionary<string, object?> p, string key, bool fallback, string owner, Action<string> warn) =>
        Read(p, key, fallback, owner, warn, v => v as bool?, "true or false");

    public static string? Text(IReadOnlyDictionary<string, object?> p, string key, string? fallback, string owner, Action<string> warn) =>
        p.TryGetValue(key, out object? v) && v is not null ? v as string ?? Bad(key, owner, "a string", warn, fallback) : fallback;

    public static Double3 Vector(IReadOnlyDictionary<string, object?> p, string key, Double3 fallback, string owner, Action<string> warn) =>
        Read(p, key, fallback, owner, warn, v => v is Double3 d && d.IsFinite() ? d : null, "a Vector3");

    public static GodotVector2 Vector2(IReadOnlyDictionary<string, object?> p, string key, GodotVector2 fallback, string owner, Action<string> warn) =>
        Read(p, key, fallback, owner, warn, v => v as GodotVector2?, "a Vector2");

    public static GodotColor Color(IReadOnlyDictionary<string, object?> p, string key, GodotColor fallback, string owner, Action<string> warn) =>
        Read(p, key, fallback, owner, warn, v => v as GodotColor?, "a Color");

    /// <summary>An enum stored as its integer; values outside the enum are reported and replaced.</summary>
    public static TEnum Enum<TEnum>(IReadOnlyDictionary<string, object?> p, string key, TEnum fallback, string owner, Action<string> warn) where TEnum : struct, Enum
    {
        int raw = Integer(p, key, Convert.ToInt32(fallback, System.Globalization.CultureInfo.InvariantCulture), owner, warn);
        foreach (TEnum e in System.Enum.GetValues<TEnum>())
            if (Convert.ToInt32(e, System.Globalization.CultureInfo.InvariantCulture) == raw) return e;
        warn($"{owner}: {key} = {raw} is not a {typeof(TEnum).Name} ({string.Join(", ", System.Enum.GetNames<TEnum>())}); using {fallback}");
        return fallback;
    }

    private static T Read<T>(IReadOnlyDictionary<string, object?> p, string key, T fallback, string owner, Action<string> warn, Func<object, T?> convert, string expected) where T : struct
    {
        if (!p.TryGetValue(key, out object? v) || v is null) return fallback;
        T? r = convert(v);
        return r ?? Bad(key, owner, expected, warn, fallback);
    }

    private static T Bad<T>(string key, string owner, string expected, Action<string> warn, T fallback)
    {
        warn($"{owner}: {key} should be {expected}; using the default");
        return fallback;
    }
}
