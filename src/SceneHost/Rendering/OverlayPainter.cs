using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>Draws recorded debug rays (green), their hits (yellow) and hit normals (magenta) over an 8-bit image.</summary>
public static class OverlayPainter
{
    /// <summary>World length of the drawn hit normals.</summary>
    public const double NormalLength = 0.3;

    public static void Paint(byte[] rgb, int width, int height, CameraDesc camera, IReadOnlyList<DebugRay> rays)
    {
        var projector = new Projector(camera, width, height);
        foreach (DebugRay ray in rays)
        {
            foreach (var seg in ray.Chain) Line(rgb, width, height, projector, seg.A, seg.B, 40, 230, 60);
            if (ray.Hit)
            {
                Line(rgb, width, height, projector, ray.HitPosition, ray.HitPosition + ray.HitNormal * NormalLength, 240, 40, 220);
                if (projector.TryProject(ray.HitPosition, out double hx, out double hy)) Dot(rgb, width, height, (int)hx, (int)hy, 255, 230, 40);
            }
            Dot(rgb, width, height, ray.X, ray.Y, 255, 255, 255);
        }
    }

    private static void Line(byte[] rgb, int w, int h, in Projector p, Double3 a, Double3 b, byte r, byte g, byte bl)
    {
        if (!p.ClipToFront(ref a, ref b)) return;
        if (!p.TryProject(a, out double x0, out double y0) || !p.TryProject(b, out double x1, out double y1)) return;
        double steps = Math.Min(Math.Ceiling(Math.Max(Math.Abs(x1 - x0), Math.Abs(y1 - y0))), 4 * (w + h));
        for (int i = 0; i <= steps; i++)
        {
            double t = steps > 0 ? i / steps : 0;
            Put(rgb, w, h, (int)Math.Round(x0 + (x1 - x0) * t), (int)Math.Round(y0 + (y1 - y0) * t), r, g, bl);
        }
    }

    private static void Dot(byte[] rgb, int w, int h, int x, int y, byte r, byte g, byte b)
    {
        for (int dy = -1; dy <= 1; dy++) for (int dx = -1; dx <= 1; dx++) Put(rgb, w, h, x + dx, y + dy, r, g, b);
    }

    private static void Put(byte[] rgb, int w, int h, int x, int y, byte r, byte g, byte b)
    {
        if (x < 0 || y < 0 || x >= w || y >= h) return;
        int o = (y * w + x) * 3;
        rgb[o] = r; rgb[o + 1] = g; rgb[o + 2] = b;
    }

    /// <summary>The pinhole camera's inverse: world point → film coordinates.</summary>
    private readonly struct Projector
    {
        private const double Near = 1e-3;
        private readonly Double3 _o, _right, _up, _forward;
        private readonly double _tanY, _aspect;
        private readonly int _w, _h;

        public Projector(CameraDesc c, int w, int h)
        {
            _o = c.WorldFromCamera.T;
            _right = c.WorldFromCamera.TransformVector(Double3.UnitX).Normalized();
            _up = c.WorldFromCamera.TransformVector(Double3.UnitY).Normalized();
            _forward = -c.WorldFromCamera.TransformVector(Double3.UnitZ).Normalized();
            _tanY = Math.Tan(c.FovYDegrees * Math.PI / 360);
            _aspect = (double)w / h;
            _w = w; _h = h;
        }

        private double Depth(Double3 p) => Double3.Dot(p - _o, _forward);

        /// <summary>Cuts the part of a→b behind the near plane; false if all of it is behind.</summary>
        public bool ClipToFront(ref Double3 a, ref Double3 b)
        {
            double da = Depth(a), db = Depth(b);
            if (da < Near && db < Near) return false;
            if (da < Near) a = Double3.Lerp(a, b, (Near - da) / (db - da));
            else if (db < Near) b = Double3.Lerp(a, b, (Near - da) / (db - da));
            return true;
        }

        public bool TryProject(Double3 p, out double x, out double y)
        {
            Double3 d = p - _o;
            double z = Double3.Dot(d, _forward);
            x = y = 0;
            if (z < Near) return false;
            double sx = Double3.Dot(d, _right) / z / (_tanY * _aspect), sy = Double3.Dot(d, _up) / z / _tanY;
            x = (sx + 1) / 2 * _w; y = (1 - sy) / 2 * _h;
            return double.IsFinite(x) && double.IsFinite(y);
        }
    }
}
