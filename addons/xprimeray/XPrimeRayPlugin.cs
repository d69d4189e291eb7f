#if TOOLS
using Godot;
using XPrimeRay.GodotAdapter;
using XPrimeRay.SceneHost.Godot;

namespace XPrimeRay.Addon;

/// <summary>
/// Editor side of the addon. The nodes register themselves ([GlobalClass]); the plugin adds one tool:
/// "xPRIMEray: check scene", which maps the edited scene exactly as GrinFilmCamera will and prints what
/// it cannot render.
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
        var warnings = new System.Collections.Generic.List<string>();
        var scene = GodotSceneMapper.Map(LiveSceneReader.Read(root), warnings, root.Name);
        GD.Print($"xPRIMEray: {scene.Fields.Count} field(s), {scene.Primitives.Count} primitive(s), film {scene.Camera.Width}x{scene.Camera.Height}.");
        foreach (string w in warnings) GD.PushWarning("xPRIMEray: " + w);
    }
}
#endif
