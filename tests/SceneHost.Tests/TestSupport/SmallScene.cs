namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>
/// A tiny valid scene (16×9, one Luneburg lens, one ball, solid background) that renders in milliseconds.
/// Bad-input tests make one edit to it; each key sits on its own line so an edit moves no other error position.
/// </summary>
internal static class SmallScene
{
    public const string Text = """
        {
          "format": "xprimeray-scene/1",
          "name": "small",
          "camera": {
            "position": [0, 1, 4],
            "lookAt": [0, 1, 0],
            "fovY": 45,
            "resolution": [16, 9]
          },
          "fields": [
            {
              "name": "lens",
              "profile": "Luneburg",
              "rInner": 0,
              "rOuter": 0.8,
              "transform": { "position": [0, 1, 0] }
            }
          ],
          "objects": [
            { "name": "ball", "type": "sphere", "center": [0, 1, -2], "radius": 0.5 }
          ],
          "background": { "type": "solid", "color": [0.1, 0.1, 0.1] }
        }
        """;

    /// <summary>The scene with <paramref name="find"/> (which must occur exactly once) replaced.</summary>
    public static string With(string find, string replace)
    {
        int at = Text.IndexOf(find, System.StringComparison.Ordinal);
        if (at < 0 || Text.IndexOf(find, at + 1, System.StringComparison.Ordinal) >= 0)
            throw new System.ArgumentException($"'{find}' must occur exactly once in the small scene.", nameof(find));
        return Text.Remove(at, find.Length).Insert(at, replace);
    }
}
