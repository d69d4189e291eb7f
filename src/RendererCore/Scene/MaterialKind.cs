namespace XPrimeRay.RendererCore.Scene;

/// <summary>How a surface treats the light arriving at it (docs/SCENE_FORMAT.md, "Materials").</summary>
public enum MaterialKind : byte
{
    /// <summary>Lambert under the light (with its shadow) plus ambient, plus emission.</summary>
    Diffuse = 0,
    /// <summary>A perfect specular reflector whose base colour is its reflectance per channel.</summary>
    Mirror = 1,
    /// <summary>A smooth boundary of a homogeneous medium of index <see cref="MaterialDesc.Ior"/>: Fresnel reflection and Snell refraction.</summary>
    Dielectric = 2,
    /// <summary>Emits its emission colour and reflects nothing.</summary>
    Emissive = 3,
}
