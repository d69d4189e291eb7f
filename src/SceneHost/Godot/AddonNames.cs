namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// Class and exported-property names of the addon's nodes (addons/xprimeray). A .tscn stores a C# export
/// under its member name, so these strings are the contract between the nodes, the .tscn reader and the
/// mapper; a test checks each one against the node classes.
/// </summary>
public static class AddonNames
{
    public const string FieldSource3D = "FieldSource3D";
    public const string FieldGrid3D = "FieldGrid3D";
    public const string GrinFilmCamera = "GrinFilmCamera";
    public const string FieldProbe3D = "FieldProbe3D";
    public const string FilmOverlay2D = "FilmOverlay2D";
    public const string RayBundle3D = "RayBundle3D";
    public const string PerfReadout = "PerfReadout";

    /// <summary>Addon nodes that only observe a render and add nothing to the scene.</summary>
    public static readonly string[] DiagnosticNodes = [FieldProbe3D, FilmOverlay2D, RayBundle3D, PerfReadout];

    /// <summary>FieldSource3D exports (charter §7.1 plus the core's lens profiles and Expression curves).</summary>
    public static class Field
    {
        public const string Enabled = "Enabled";
        public const string Model = "Model";
        public const string Shape = "Shape";
        public const string Curve = "Curve";
        public const string A = "A";
        public const string B = "B";
        public const string C = "C";
        public const string RInner = "RInner";
        public const string ROuter = "ROuter";
        public const string Amplitude = "Amplitude";
        public const string ProfileRadius = "ProfileRadius";
        public const string Expression = "Expression";
        public const string SlabY = "SlabY";
    }

    /// <summary>FieldGrid3D exports.</summary>
    public static class Grid
    {
        public const string Resolution = "Resolution";
    }

    /// <summary>GrinFilmCamera exports that shape the snapshot (film, samples, transport).</summary>
    public static class Camera
    {
        public const string FilmWidth = "FilmWidth";
        public const string FilmHeight = "FilmHeight";
        public const string SamplesPerPixel = "SamplesPerPixel";
        public const string Transport = "Transport";
        public const string Integrator = "Integrator";
        public const string Tolerance = "Tolerance";
        public const string StepLength = "StepLength";
        public const string MinStepLength = "MinStepLength";
        public const string MaxStepLength = "MaxStepLength";
        public const string CollisionEveryNSteps = "CollisionEveryNSteps";
        public const string MaxSteps = "MaxSteps";
        public const string EscapeRadius = "EscapeRadius";
        public const string Exposure = "Exposure";
        public const string Seed = "Seed";
        public const string BendBeta = "BendBeta";
        public const string BendGamma = "BendGamma";
        public const string BendScale = "BendScale";
    }
}
