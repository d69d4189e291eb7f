using System;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Text.Json.Nodes;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// A copy of a scene file with camera settings changed, for sweep keys that are no <c>--set</c> key. The copy lives in the
/// sweep's folder, so every relative <c>"file"</c> reference (meshes, sky images) is rewritten to the absolute path it meant.
/// </summary>
public static class SceneVariant
{
    /// <summary><c>camera.inclination</c>: degrees between the camera's offset from lookAt and the camera's up vector.</summary>
    public const string Inclination = "camera.inclination";

    public static bool Handles(string key) => key == Inclination;

    /// <summary>The copy's text: the scene with the camera keys applied.</summary>
    /// <exception cref="UsageException">The scene cannot take the setting (no lookAt, camera on the up axis, a value out of range).</exception>
    public static string Derive(string scenePath, (string Key, string Value)[] settings)
    {
        JsonNode root;
        try
        {
            root = JsonNode.Parse(File.ReadAllText(scenePath), documentOptions: new JsonDocumentOptions { CommentHandling = JsonCommentHandling.Skip, AllowTrailingCommas = true })
                ?? throw new UsageException($"'{scenePath}' is empty.");
        }
        catch (JsonException e) { throw new UsageException($"'{scenePath}' is not JSON ({e.Message}); sweep keys camera.* need a .json scene."); }
        foreach (var (key, value) in settings)
        {
            if (key != Inclination) throw new UsageException($"--vary {key}: not a key this sweep can set.");
            SetInclination(root, Degrees(value));
        }
        Absolutise(root, Path.GetDirectoryName(Path.GetFullPath(scenePath))!);
        // An editor's schema hint, relative to the original's folder: it would point nowhere from the copy.
        if (root is JsonObject top) top.Remove("$schema");
        return "// Written by xprimeray sweep from " + Path.GetFileName(scenePath) + " (" + string.Join(", ", settings.Select(s => $"{s.Key}={s.Value}")) + ").\n"
            + root.ToJsonString(new JsonSerializerOptions { WriteIndented = true }) + "\n";
    }

    private static double Degrees(string value)
    {
        if (!double.TryParse(value, NumberStyles.Float, CultureInfo.InvariantCulture, out double d) || !(d > 0 && d < 180))
            throw new UsageException($"--vary {Inclination}: '{value}' must be a number of degrees strictly between 0 and 180 (at 0 and 180 the camera looks along its up vector).");
        return d;
    }

    private static void SetInclination(JsonNode root, double degrees)
    {
        if (root["camera"] is not JsonObject camera || camera["position"] is not JsonArray pos || camera["lookAt"] is not JsonArray at)
            throw new UsageException($"--vary {Inclination} needs a camera given by \"position\" and \"lookAt\".");
        Double3 p = Vec(pos), target = Vec(at);
        Double3 up = camera["up"] is JsonArray u ? Vec(u) : Double3.UnitY;
        up = up * (1 / Math.Sqrt(Double3.Dot(up, up)));
        Double3 offset = p - target;
        double distance = Math.Sqrt(Double3.Dot(offset, offset));
        Double3 across = offset - up * Double3.Dot(offset, up);
        double acrossLength = Math.Sqrt(Double3.Dot(across, across));
        // The azimuth is kept; it is undefined when the camera sits on the up axis through lookAt.
        if (!(acrossLength > 1e-9 * distance))
            throw new UsageException($"--vary {Inclination}: the camera is on its up axis through lookAt, so it has no azimuth to keep; move it off the axis.");
        double i = degrees * Math.PI / 180;
        Double3 q = target + (up * Math.Cos(i) + across * (1 / acrossLength) * Math.Sin(i)) * distance;
        camera["position"] = new JsonArray(q.X, q.Y, q.Z);
    }

    private static Double3 Vec(JsonArray a) =>
        a.Count == 3 && a.All(v => v is JsonValue jv && jv.TryGetValue(out double _))
            ? new Double3(a[0]!.GetValue<double>(), a[1]!.GetValue<double>(), a[2]!.GetValue<double>())
            : throw new UsageException("camera position, lookAt and up must be [x, y, z] numbers for camera.* sweep keys.");

    private static void Absolutise(JsonNode node, string folder)
    {
        switch (node)
        {
            case JsonObject o:
                foreach (var (name, child) in o.ToList())
                {
                    if (name == "file" && child is JsonValue v && v.TryGetValue(out string? file) && !Path.IsPathRooted(file) && !file.StartsWith("res://", StringComparison.Ordinal))
                        o[name] = Path.GetFullPath(Path.Combine(folder, file));
                    else if (child is not null) Absolutise(child, folder);
                }
                break;
            case JsonArray a:
                foreach (JsonNode? child in a) if (child is not null) Absolutise(child, folder);
                break;
        }
    }
}
