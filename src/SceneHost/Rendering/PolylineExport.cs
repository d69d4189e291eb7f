using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;
using System.Text.Json;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>Debug rays as polylines: JSON (pixel, points, each segment's radius bound and universe, hit) or Wavefront OBJ (one line element per ray).</summary>
public static class PolylineExport
{
    public static void Write(string path, IReadOnlyList<DebugRay> rays) => AtomicFileWriter.WriteAllBytes(path, Encode(path, rays));

    /// <summary>The file's bytes: OBJ when <paramref name="path"/> ends in .obj, JSON otherwise.</summary>
    public static byte[] Encode(string path, IReadOnlyList<DebugRay> rays) =>
        path.EndsWith(".obj", StringComparison.OrdinalIgnoreCase) ? Obj(rays) : Json(rays);

    private static byte[] Json(IReadOnlyList<DebugRay> rays)
    {
        using var stream = new MemoryStream();
        using (var w = new Utf8JsonWriter(stream, new JsonWriterOptions { Indented = true }))
        {
            w.WriteStartObject();
            w.WriteStartArray("rays");
            foreach (DebugRay r in rays)
            {
                w.WriteStartObject();
                w.WriteNumber("x", r.X);
                w.WriteNumber("y", r.Y);
                w.WriteStartArray("points");
                if (r.Chain.Count > 0) Point(w, r.Chain[0].A);
                foreach (var s in r.Chain) Point(w, s.B);
                w.WriteEndArray();
                w.WriteStartArray("radius_bounds");
                foreach (var s in r.Chain) w.WriteNumberValue(s.RadiusBound);
                w.WriteEndArray();
                w.WriteStartArray("universes");
                foreach (var s in r.Chain) w.WriteNumberValue(s.Universe);
                w.WriteEndArray();
                if (r.Hit)
                {
                    w.WriteStartObject("hit");
                    w.WritePropertyName("position"); Point(w, r.HitPosition);
                    w.WritePropertyName("normal"); Point(w, r.HitNormal);
                    w.WriteEndObject();
                }
                else w.WriteNull("hit");
                w.WriteEndObject();
            }
            w.WriteEndArray();
            w.WriteEndObject();
        }
        return stream.ToArray();
    }

    private static void Point(Utf8JsonWriter w, Double3 p)
    {
        w.WriteStartArray();
        w.WriteNumberValue(p.X); w.WriteNumberValue(p.Y); w.WriteNumberValue(p.Z);
        w.WriteEndArray();
    }

    private static byte[] Obj(IReadOnlyList<DebugRay> rays)
    {
        var inv = CultureInfo.InvariantCulture;
        var sb = new StringBuilder("# xPRIMEray debug rays: one polyline (l) per pixel ray, a second for the hit normal\n");
        int vertex = 0;
        foreach (DebugRay r in rays)
        {
            if (r.Chain.Count == 0) continue;
            sb.Append(inv, $"o ray_{r.X}_{r.Y}\n");
            int first = vertex + 1;
            sb.Append(inv, $"v {r.Chain[0].A.X:R} {r.Chain[0].A.Y:R} {r.Chain[0].A.Z:R}\n");
            vertex++;
            foreach (var s in r.Chain) { sb.Append(inv, $"v {s.B.X:R} {s.B.Y:R} {s.B.Z:R}\n"); vertex++; }
            sb.Append('l');
            for (int i = first; i <= vertex; i++) sb.Append(inv, $" {i}");
            sb.Append('\n');
            if (!r.Hit) continue;
            Double3 tip = r.HitPosition + r.HitNormal * OverlayPainter.NormalLength;
            sb.Append(inv, $"v {r.HitPosition.X:R} {r.HitPosition.Y:R} {r.HitPosition.Z:R}\nv {tip.X:R} {tip.Y:R} {tip.Z:R}\n");
            vertex += 2;
            sb.Append(inv, $"l {vertex - 1} {vertex}\n");
        }
        return Encoding.UTF8.GetBytes(sb.ToString());
    }
}
