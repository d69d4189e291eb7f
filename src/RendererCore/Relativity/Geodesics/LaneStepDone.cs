using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// One lane's accepted step as the lane-parallel loop hands it on: the step taken and the controller's next proposal,
/// and what the lanes computed for its whole step (θ = ¾ point, polyline length, RadiusBound, null violation, and the
/// orbital radius of its end).
/// </summary>
internal readonly record struct LaneStepDone(double Taken, double NextStep, Double3 BeforeEnd, double Polyline, double Radius, double Violation, double EndRadius);
