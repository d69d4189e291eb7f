namespace XPrimeRay.RendererCore.Optics;

/// <summary>What happened to a ray at the end of a segment (stable byte values: they travel in <c>RaySeg</c> and trace output).</summary>
public enum InterfaceEvent : byte
{
    /// <summary>The segment ends without an interface (the path continues smoothly, or the ray stops).</summary>
    None = 0,
    /// <summary>Crossed an index jump and refracted by Snell's law; the reflected branch (weight R) was not followed.</summary>
    Refract = 1,
    /// <summary>Reflected at an index jump or a surface; the transmitted branch (weight 1 − R) was not followed.</summary>
    Reflect = 2,
    /// <summary>Total internal reflection at an index jump (R = 1, nothing is transmitted).</summary>
    TotalInternalReflection = 3,
}
