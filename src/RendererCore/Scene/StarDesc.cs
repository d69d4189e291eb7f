using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>
/// A point star of a <see cref="BackgroundKind.Stars"/> sky: where it lies (a direction in the sky's own frame, any
/// length) and its flux, the radiance integrated over its image (linear RGB per steradian-weighted unit: a star of flux F
/// adds F to the sum of radiance × pixel solid angle over an unlensed image).
/// </summary>
public readonly record struct StarDesc(Double3 Direction, Double3 Flux);
