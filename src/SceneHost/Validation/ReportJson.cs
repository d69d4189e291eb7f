using System;
using System.Collections.Generic;
using System.IO;
using System.Text.Json;

namespace XPrimeRay.SceneHost.Validation;

/// <summary>The validation report as JSON (<c>"format": "xprimeray-validation/1"</c>), and back for <c>--rerun</c>.</summary>
public static class ReportJson
{
    public const string Format = "xprimeray-validation/1";

    public static byte[] Write(ValidationReport r)
    {
        using var stream = new MemoryStream();
        using (var w = new Utf8JsonWriter(stream, new JsonWriterOptions { Indented = true }))
        {
            w.WriteStartObject();
            w.WriteString("format", Format);
            w.WriteString("command_line", r.CommandLine);
            w.WriteString("version", r.Version);
            w.WriteString("runtime", r.Runtime);
            w.WriteString("os", r.Os);
            w.WriteString("config_hash", r.ConfigHash);
            w.WriteStartObject("config");
            foreach (var (k, v) in r.Config) w.WriteString(k, v);
            w.WriteEndObject();
            w.WriteBoolean("passed", r.Passed);
            w.WriteStartArray("suites");
            foreach (SuiteResult s in r.Suites)
            {
                w.WriteStartObject();
                w.WriteString("name", s.Suite);
                w.WriteStartArray("cases");
                foreach (ValidationCase c in s.Cases)
                {
                    w.WriteStartObject();
                    w.WriteString("name", c.Name);
                    w.WriteString("oracle", c.Oracle);
                    w.WriteString("source", c.Source);
                    w.WriteNumber("tolerance", c.Tolerance);
                    Number(w, "measured", c.Measured);
                    w.WriteBoolean("passed", c.Passed);
                    w.WriteNumber("steps", c.Steps);
                    w.WriteNumber("milliseconds", c.Milliseconds);
                    w.WriteString("detail", c.Detail);
                    w.WriteEndObject();
                }
                w.WriteEndArray();
                w.WriteStartArray("plots");
                foreach (Plot p in s.Plots)
                {
                    w.WriteStartObject();
                    w.WriteString("id", p.Id); w.WriteString("title", p.Title); w.WriteString("x", p.XLabel); w.WriteString("y", p.YLabel);
                    w.WriteBoolean("log_x", p.LogX); w.WriteBoolean("log_y", p.LogY); w.WriteBoolean("equal_aspect", p.EqualAspect);
                    w.WriteStartArray("series");
                    foreach (PlotSeries ps in p.Series)
                    {
                        w.WriteStartObject();
                        w.WriteString("name", ps.Name);
                        w.WriteBoolean("dashed", ps.Dashed);
                        w.WriteBoolean("markers", ps.Markers);
                        w.WriteStartArray("points");
                        // JSON has no NaN or ∞; a point without a value is left out (the HTML plot skips it too).
                        foreach (var (x, y) in ps.Points)
                            if (double.IsFinite(x) && double.IsFinite(y)) { w.WriteStartArray(); w.WriteNumberValue(x); w.WriteNumberValue(y); w.WriteEndArray(); }
                        w.WriteEndArray();
                        w.WriteEndObject();
                    }
                    w.WriteEndArray();
                    w.WriteEndObject();
                }
                w.WriteEndArray();
                w.WriteStartArray("images");
                foreach (ValidationImage img in s.Images)
                {
                    w.WriteStartObject();
                    w.WriteString("name", img.Name);
                    w.WriteString("caption", img.Caption);
                    w.WriteString("png_base64", Convert.ToBase64String(img.Png));
                    w.WriteEndObject();
                }
                w.WriteEndArray();
                w.WriteEndObject();
            }
            w.WriteEndArray();
            w.WriteEndObject();
        }
        return stream.ToArray();
    }

    // JSON has no NaN or infinity; a non-finite measurement is written as a string so the report stays valid.
    private static void Number(Utf8JsonWriter w, string name, double v)
    {
        if (double.IsFinite(v)) w.WriteNumber(name, v); else w.WriteString(name, v.ToString(System.Globalization.CultureInfo.InvariantCulture));
    }

    /// <summary>Reads a report written by <see cref="Write"/> (cases, images and configuration; plots are not needed to compare).</summary>
    public static ValidationReport Read(string path)
    {
        byte[] bytes;
        try { bytes = Files.InputFile.ReadAllBytes(path, Files.InputLimits.SceneFileBytes, "validation report"); }
        catch (Files.InputFileException e) { throw new UsageException(e.Message + "."); }
        using var doc = JsonDocument.Parse(bytes);
        JsonElement root = doc.RootElement;
        if (!root.TryGetProperty("format", out var f) || f.GetString() != Format)
            throw new UsageException($"'{path}' is not an xPRIMEray validation report (expected \"format\": \"{Format}\").");
        var config = new Dictionary<string, string>(StringComparer.Ordinal);
        foreach (var p in root.GetProperty("config").EnumerateObject()) config[p.Name] = p.Value.GetString() ?? "";
        var suites = new List<SuiteResult>();
        foreach (var s in root.GetProperty("suites").EnumerateArray())
        {
            string suite = s.GetProperty("name").GetString()!;
            var cases = new List<ValidationCase>();
            foreach (var c in s.GetProperty("cases").EnumerateArray())
            {
                JsonElement m = c.GetProperty("measured");
                double measured = m.ValueKind == JsonValueKind.Number ? m.GetDouble() : double.Parse(m.GetString()!, System.Globalization.CultureInfo.InvariantCulture);
                cases.Add(new ValidationCase(suite, c.GetProperty("name").GetString()!, c.GetProperty("oracle").GetString()!, c.GetProperty("source").GetString()!,
                    c.GetProperty("tolerance").GetDouble(), measured, c.GetProperty("steps").GetInt64(), c.GetProperty("milliseconds").GetDouble(),
                    c.GetProperty("detail").GetString()!));
            }
            var images = new List<ValidationImage>();
            foreach (var i in s.GetProperty("images").EnumerateArray())
                images.Add(new ValidationImage(i.GetProperty("name").GetString()!, i.GetProperty("caption").GetString()!, Convert.FromBase64String(i.GetProperty("png_base64").GetString()!)));
            suites.Add(new SuiteResult(suite, cases, [], images));
        }
        return new ValidationReport(root.GetProperty("command_line").GetString()!, root.GetProperty("version").GetString()!,
            root.GetProperty("runtime").GetString()!, root.GetProperty("os").GetString()!, config, root.GetProperty("config_hash").GetString()!, suites);
    }
}
