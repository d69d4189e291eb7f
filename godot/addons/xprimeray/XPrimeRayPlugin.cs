#nullable enable
#if TOOLS
using Godot;
using XPrimeRay.GodotAdapter;

namespace XPrimeRay.Addon;

/// <summary>
/// Editor side of the addon. The nodes (FieldSource3D, MetricSource3D, GrinFilmCamera, …) register themselves
/// ([GlobalClass]); the plugin adds one tool: "xPRIMEray: check scene", which maps the edited scene exactly as
/// GrinFilmCamera will (<see cref="SceneCheck"/>) and prints what it works around and what stops a render.
/// </summary>
[Tool]
public partial class XPrimeRayPlugin : EditorPlugin
{
    private const string MenuItem = "xPRIMEray: check scene";

    public override void _EnterTree() => AddToolMenuItem(MenuItem, Callable.From(CheckScene));

    public override void _ExitTree() => RemoveToolMenuItem(MenuItem);

    private static void CheckScene()
    {
        Node? root = EditorInterface.Singleton.GetEditedSceneRoot();
        if (root is null) { GD.Print("xPRIMEray: no scene is open."); return; }
        SceneCheckReport report = SceneCheck.Run(LiveSceneReader.Read(root), root.Name);
        GD.Print("xPRIMEray: " + report.Summary);
        foreach (string w in report.Warnings) GD.PushWarning("xPRIMEray: " + w);
        foreach (string e in report.Errors) GD.PushError("xPRIMEray: " + e);
    }
}
#endif
