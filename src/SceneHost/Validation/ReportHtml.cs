using System;
using System.Globalization;
using System.Linq;
using System.Net;
using System.Text;

namespace XPrimeRay.SceneHost.Validation;

/// <summary>
/// The validation report as one self-contained HTML page: no network, plots as inline SVG, images as data URIs.
/// A small script checks on load that every image decoded and every plot has curves, and records the result in
/// <c>&lt;body data-status&gt;</c> and <c>#load-check</c> (the headless-browser test reads them).
/// </summary>
public static class ReportHtml
{
    private static readonly string[] Palette = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2"];
    private static readonly CultureInfo Inv = CultureInfo.InvariantCulture;

    public static string Write(ValidationReport r)
    {
        var sb = new StringBuilder();
        sb.Append("<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>xPRIMEray validation report</title><style>")
          .Append("body{font-family:system-ui,sans-serif;margin:2em;max-width:1100px;color:#222}table{border-collapse:collapse;width:100%;margin:1em 0}")
          .Append("td,th{border:1px solid #ccc;padding:4px 6px;font-size:13px;vertical-align:top}th{background:#f3f3f3}.pass{color:#186a18;font-weight:bold}")
          .Append(".fail{color:#b00;font-weight:bold}code,pre{background:#f6f6f6;padding:2px 4px}figure{display:inline-block;margin:0.5em}svg.plot{background:#fff;border:1px solid #ddd}")
          .Append("</style></head><body data-status=\"loading\">");
        sb.Append("<h1>xPRIMEray validation report</h1>");
        sb.Append(CultureInfo.InvariantCulture, $"<p class=\"{(r.Passed ? "pass" : "fail")}\">{(r.Passed ? "All cases passed" : "Some cases FAILED")}: {r.Cases.Count(c => c.Passed)} of {r.Cases.Count()} within tolerance.</p>");
        sb.Append("<table><tr><th>command line</th><td><code>").Append(E(r.CommandLine)).Append("</code></td></tr>")
          .Append("<tr><th>version</th><td>").Append(E(r.Version)).Append("</td></tr><tr><th>runtime</th><td>").Append(E(r.Runtime)).Append(" on ").Append(E(r.Os)).Append("</td></tr>")
          .Append("<tr><th>configuration hash</th><td><code>").Append(E(r.ConfigHash)).Append("</code></td></tr><tr><th>configuration</th><td><pre>")
          .Append(E(string.Join("\n", r.Config.OrderBy(k => k.Key, StringComparer.Ordinal).Select(k => $"{k.Key}={k.Value}")))).Append("</pre></td></tr></table>");
        sb.Append("<p>Rerun with <code>xprimeray validate --rerun REPORT.json</code> to check that every measured value is reproduced bit for bit.</p>");
        foreach (SuiteResult s in r.Suites)
        {
            sb.Append("<h2>Suite ").Append(E(s.Suite)).Append("</h2><table><tr><th>case</th><th>oracle</th><th>source</th><th>tolerance</th><th>measured</th><th>result</th><th>steps</th><th>ms</th><th>detail</th></tr>");
            foreach (ValidationCase c in s.Cases)
                sb.Append(Inv, $"<tr><td>{E(c.Name)}</td><td>{E(c.Oracle)}</td><td>{E(c.Source)}</td><td>{c.Tolerance:G3}</td><td>{c.Measured:G4}</td>")
                  .Append(Inv, $"<td class=\"{(c.Passed ? "pass" : "fail")}\">{(c.Passed ? "pass" : "FAIL")}</td><td>{c.Steps}</td><td>{c.Milliseconds:F1}</td><td>{E(c.Detail)}</td></tr>");
            sb.Append("</table>");
            foreach (Plot p in s.Plots) sb.Append("<figure>").Append(Svg(p)).Append("<figcaption>").Append(E(p.Title)).Append("</figcaption></figure>");
            foreach (ValidationImage img in s.Images)
                sb.Append("<figure><img class=\"validation-image\" alt=\"").Append(E(img.Name)).Append("\" src=\"data:image/png;base64,").Append(Convert.ToBase64String(img.Png))
                  .Append("\"><figcaption>").Append(E(img.Caption)).Append("</figcaption></figure>");
        }
        sb.Append("<pre id=\"load-check\">checking…</pre><script>")
          .Append("window.addEventListener('load',function(){var imgs=[].slice.call(document.querySelectorAll('img.validation-image'));")
          .Append("var okImgs=imgs.filter(function(i){return i.complete&&i.naturalWidth>0;}).length;")
          .Append("var plots=[].slice.call(document.querySelectorAll('svg.plot'));var okPlots=plots.filter(function(p){return p.querySelectorAll('polyline').length>0;}).length;")
          .Append("var ok=okImgs===imgs.length&&okPlots===plots.length;document.getElementById('load-check').textContent='images '+okImgs+'/'+imgs.length+', plots '+okPlots+'/'+plots.length;")
          .Append("document.body.setAttribute('data-status',ok?'ready':'broken');});</script></body></html>");
        return sb.ToString();
    }

    private static string E(string s) => WebUtility.HtmlEncode(s);

    private static string Svg(Plot p)
    {
        const double W = 520, H = 320, L = 70, Rm = 20, T = 20, B = 50;
        var pts = p.Series.SelectMany(s => s.Points).Where(q => Usable(q.X, p.LogX) && Usable(q.Y, p.LogY)).ToList();
        var sb = new StringBuilder();
        sb.Append(Inv, $"<svg class=\"plot\" data-plot=\"{E(p.Id)}\" xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{H}\" viewBox=\"0 0 {W} {H}\">");
        if (pts.Count == 0) return sb.Append("<text x=\"20\" y=\"40\">no data</text></svg>").ToString();
        double x0 = pts.Min(q => F(q.X, p.LogX)), x1 = pts.Max(q => F(q.X, p.LogX)), y0 = pts.Min(q => F(q.Y, p.LogY)), y1 = pts.Max(q => F(q.Y, p.LogY));
        if (x1 - x0 < 1e-12) { x0 -= 1; x1 += 1; }
        if (y1 - y0 < 1e-12) { y0 -= 1; y1 += 1; }
        if (p.EqualAspect && !p.LogX && !p.LogY)
        {
            // Widen the shorter range about its middle so one unit spans the same length on both axes.
            double perX = (x1 - x0) / (W - L - Rm), perY = (y1 - y0) / (H - T - B), per = Math.Max(perX, perY);
            double mx = 0.5 * (x0 + x1), my = 0.5 * (y0 + y1);
            x0 = mx - 0.5 * per * (W - L - Rm); x1 = mx + 0.5 * per * (W - L - Rm);
            y0 = my - 0.5 * per * (H - T - B); y1 = my + 0.5 * per * (H - T - B);
        }
        double Px(double x) => L + (F(x, p.LogX) - x0) / (x1 - x0) * (W - L - Rm);
        double Py(double y) => H - B - (F(y, p.LogY) - y0) / (y1 - y0) * (H - T - B);
        sb.Append(Inv, $"<rect x=\"{L}\" y=\"{T}\" width=\"{W - L - Rm}\" height=\"{H - T - B}\" fill=\"none\" stroke=\"#999\"/>");
        Ticks(sb, x0, x1, p.LogX, v => Px(v), true, H - B, L);
        Ticks(sb, y0, y1, p.LogY, v => Py(v), false, H - B, L);
        sb.Append(Inv, $"<text x=\"{(L + W - Rm) / 2}\" y=\"{H - 10}\" text-anchor=\"middle\" font-size=\"12\">{E(p.XLabel)}</text>");
        sb.Append(Inv, $"<text x=\"14\" y=\"{(T + H - B) / 2}\" text-anchor=\"middle\" font-size=\"12\" transform=\"rotate(-90 14 {(T + H - B) / 2})\">{E(p.YLabel)}</text>");
        int i = 0;
        foreach (PlotSeries s in p.Series)
        {
            string color = Palette[i % Palette.Length];
            var usable = s.Points.Where(q => Usable(q.X, p.LogX) && Usable(q.Y, p.LogY)).ToList();
            if (s.Markers)
                foreach (var q in usable) sb.Append(Inv, $"<circle cx=\"{Px(q.X):F1}\" cy=\"{Py(q.Y):F1}\" r=\"2.4\" fill=\"none\" stroke=\"{color}\" stroke-width=\"1.3\"/>");
            else
            {
                string coords = string.Join(" ", usable.Select(q => string.Create(Inv, $"{Px(q.X):F1},{Py(q.Y):F1}")));
                sb.Append(Inv, $"<polyline fill=\"none\" stroke=\"{color}\" stroke-width=\"1.6\"{(s.Dashed ? " stroke-dasharray=\"5,4\"" : "")} points=\"{coords}\"/>");
            }
            sb.Append(Inv, $"<text x=\"{L + 8}\" y=\"{T + 14 + 13 * i}\" font-size=\"11\" fill=\"{color}\">{E(s.Name)}</text>");
            i++;
        }
        return sb.Append("</svg>").ToString();
    }

    private static bool Usable(double v, bool log) => double.IsFinite(v) && (!log || v > 0);
    private static double F(double v, bool log) => log ? Math.Log10(v) : v;

    private static void Ticks(StringBuilder sb, double lo, double hi, bool log, Func<double, double> map, bool xAxis, double axisY, double axisX)
    {
        var values = new System.Collections.Generic.List<double>();
        if (log) for (int e = (int)Math.Ceiling(lo); e <= (int)Math.Floor(hi); e++) values.Add(Math.Pow(10, e));
        else { double step = NiceStep((hi - lo) / 5); for (double v = Math.Ceiling(lo / step) * step; v <= hi + 1e-12; v += step) values.Add(v); }
        foreach (double v in values)
        {
            double c = map(v);
            string label = log ? $"1e{Math.Round(Math.Log10(v)).ToString(Inv)}" : v.ToString("G3", Inv);
            if (xAxis) sb.Append(Inv, $"<line x1=\"{c:F1}\" y1=\"{axisY}\" x2=\"{c:F1}\" y2=\"{axisY + 4}\" stroke=\"#666\"/><text x=\"{c:F1}\" y=\"{axisY + 16}\" font-size=\"10\" text-anchor=\"middle\">{label}</text>");
            else sb.Append(Inv, $"<line x1=\"{axisX - 4}\" y1=\"{c:F1}\" x2=\"{axisX}\" y2=\"{c:F1}\" stroke=\"#666\"/><text x=\"{axisX - 6}\" y=\"{c + 3:F1}\" font-size=\"10\" text-anchor=\"end\">{label}</text>");
        }
    }

    private static double NiceStep(double raw)
    {
        double mag = Math.Pow(10, Math.Floor(Math.Log10(raw)));
        double f = raw / mag;
        return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
    }
}
