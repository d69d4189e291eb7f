namespace XPrimeRay.RendererCore.Integrators;

/// <summary>The integrators a scene or the CLI can name.</summary>
public enum IntegratorKind : byte
{
    /// <summary>Forward Euler, first order (debugging only).</summary>
    Euler = 0,
    /// <summary>Explicit midpoint, second order.</summary>
    Midpoint = 1,
    /// <summary>Classical Runge–Kutta, fourth order.</summary>
    RK4 = 2,
    /// <summary>Runge–Kutta–Fehlberg 4(5), adaptive.</summary>
    RKF45 = 3,
    /// <summary>Dormand–Prince 5(4), adaptive with dense output.</summary>
    DOPRI5 = 4,
    /// <summary>Störmer–Verlet (leapfrog), second order, symplectic.</summary>
    Verlet = 5,
    /// <summary>Implicit midpoint, second order, symplectic for any Hamiltonian (fixed-point stage solve).</summary>
    ImplicitMidpoint = 6,
}
