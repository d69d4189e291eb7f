using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Validation.KerrObservers;

/// <summary>
/// The frame a camera at a scene position is expected to see with, built by the oracle in the FIDO's orthonormal basis from
/// closed forms: its 4-velocity u (the FIDO's own, or boosted along e_φ̂ with speed β) and its axes.
/// </summary>
/// <remarks>
/// The axes are the renderer's documented convention (docs/RELATIVITY.md, "Tetrad"): the camera's scene forward, up and
/// forward × up, as chart vectors (0, v) of the Cartesian chart, projected orthogonally to u and orthonormalised in that
/// order. The oracle applies it independently: the scene vectors go to Boyer–Lindquist components through
/// <see cref="KerrChart.Jacobian"/>, then to FIDO components (<see cref="FidoFrame.Components"/>), where the metric is
/// Minkowski's and u is (1, 0, 0, 0) or γ(1, 0, 0, β). Aberration is then plain special relativity: a photon of FIDO
/// 4-momentum p̂ = E_F(1, n_F) has camera energy −η(p̂, u) and direction of motion η(p̂, e_i)/(−η(p̂, u)); the camera looks
/// the opposite way. For a camera looking at the hole from the equator with up along the spin axis, the frame is
/// (right, up, forward) = (e_φ̂ boosted, −e_θ̂, −e_r̂) and this reduces to James et al.'s aberration formulas (appendix A.1,
/// step 3; KerrObserverOracleTests checks it).
/// </remarks>
public sealed class ExpectedCamera
{
    public FidoFrame Fido { get; }
    /// <summary>Speed of the camera relative to the FIDO, along e_φ̂.</summary>
    public double Beta { get; }
    private readonly double[] _u, _right, _up, _forward;

    /// <param name="chart">The chart the scene position and vectors are given in.</param>
    /// <param name="position">Camera position in the scene (the metric at the origin, spin along +z).</param>
    /// <param name="forward">Scene forward (unit).</param>
    /// <param name="up">Scene up (unit).</param>
    /// <param name="beta">Camera speed relative to the FIDO along e_φ̂ (0: the FIDO itself).</param>
    public ExpectedCamera(KerrChart chart, Double3 position, Double3 forward, Double3 up, double beta)
    {
        (double r, double theta, double phi) = chart.BoyerLindquist(position);
        Fido = new FidoFrame(chart.Mass, chart.Spin, r, theta);
        Beta = beta;
        double gamma = 1 / Math.Sqrt(1 - beta * beta);
        _u = [gamma, 0, 0, gamma * beta];
        double[,] j = chart.Jacobian(r, theta, phi);
        double[] F(Double3 v) => Fido.Components(KerrChart.ToBoyerLindquist(j, [0, v.X, v.Y, v.Z]));
        _forward = Orthonormal(F(forward), _u, null, null);
        _up = Orthonormal(F(up), _u, _forward, null);
        _right = Orthonormal(F(Double3.Cross(forward, up)), _u, _forward, _up);
    }

    /// <summary>The camera's orbital speed relative to the FIDO for a prograde circular equatorial orbit at its own BL radius.</summary>
    public static double CircularOrbitSpeed(KerrChart chart, Double3 position)
    {
        (double r, double theta, _) = chart.BoyerLindquist(position);
        var fido = new FidoFrame(chart.Mass, chart.Spin, r, theta);
        return fido.SpeedOf(FidoFrame.KeplerianAngularVelocity(chart.Mass, chart.Spin, r));
    }

    private static double[] Orthonormal(double[] v, double[] u, double[]? e1, double[]? e2)
    {
        double[] w = (double[])v.Clone();
        double cu = Linear.Eta(w, u);
        for (int i = 0; i < 4; i++) w[i] += cu * u[i]; // η(u, u) = −1
        foreach (double[]? e in new[] { e1, e2 })
        {
            if (e is null) continue;
            double c = Linear.Eta(w, e);
            for (int i = 0; i < 4; i++) w[i] -= c * e[i];
        }
        double n = Math.Sqrt(Linear.Eta(w, w));
        for (int i = 0; i < 4; i++) w[i] /= n;
        return w;
    }

    /// <summary>Where the camera looks (right, up, forward; unit) to see a photon moving along the unit FIDO direction n_F.</summary>
    public Double3 LookDirection(Double3 fidoDirection)
    {
        double[] p = [1, fidoDirection.X, fidoDirection.Y, fidoDirection.Z];
        double e = -Linear.Eta(p, _u);
        return new Double3(-Linear.Eta(p, _right), -Linear.Eta(p, _up), -Linear.Eta(p, _forward)) / e;
    }

    /// <summary>The unit FIDO direction of motion of the photon the camera sees along the unit look direction (right, up, forward).</summary>
    public Double3 PhotonDirection(Double3 look)
    {
        double[] p = new double[4];
        for (int i = 0; i < 4; i++) p[i] = _u[i] - look.X * _right[i] - look.Y * _up[i] - look.Z * _forward[i];
        return new Double3(p[1], p[2], p[3]) / p[0];
    }
}
