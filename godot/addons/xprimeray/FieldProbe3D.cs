#nullable enable
using Godot;
using XPrimeRay.GodotAdapter;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.Addon;

/// <summary>
/// Live readout of the field at this node (charter §12): n, ∇n and the ray acceleration for a ray along the
/// node's −Z, evaluated on the film camera's current snapshot. Shows the numbers on a Label3D child.
/// </summary>
[GlobalClass]
public partial class FieldProbe3D : Node3D
{
    /// <summary>GrinFilmCamera whose snapshot is probed; empty finds the first one in the scene tree.</summary>
    [Export] public NodePath CameraPath { get; set; } = new();
    /// <summary>Show the readout on a billboard Label3D child (made on the first probe).</summary>
    [Export] public bool ShowLabel { get; set; } = true;

    private Label3D? _label;

    /// <summary>Refractive index n at the node's position in the last probe (1 before the first).</summary>
    public double N { get; private set; } = 1;
    /// <summary>∇n at the node's position, per scene unit.</summary>
    public Vector3 Gradient { get; private set; }
    /// <summary>The ray equation's acceleration for a ray along the node's −Z (the bending per unit path length).</summary>
    public Vector3 Acceleration { get; private set; }
    /// <summary>The whole last probe (null before the first).</summary>
    public FieldProbeResult? Last { get; private set; }

    public override void _Process(double delta)
    {
        var camera = GrinFilmCamera.Find(this, CameraPath);
        if (camera?.Snapshot is not { } snapshot) return;
        FieldProbeResult r = FieldProbe.At(snapshot, Conversions.ToDouble3(GlobalPosition), Conversions.ToDouble3(-GlobalBasis.Z));
        Last = r;
        N = r.N;
        Gradient = Conversions.ToVector3(r.Gradient);
        Acceleration = Conversions.ToVector3(r.Acceleration);
        if (!ShowLabel) return;
        if (_label is null || !IsInstanceValid(_label))
        {
            _label = new Label3D { Billboard = BaseMaterial3D.BillboardModeEnum.Enabled, PixelSize = 0.002f, NoDepthTest = true };
            AddChild(_label);
        }
        _label.Text = Readouts.Probe(r);
    }
}
