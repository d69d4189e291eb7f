using System.IO;
using StbImageSharp;

namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>A PNG decoded by StbImageSharp (an independent decoder) to 8-bit RGB.</summary>
internal sealed record PngImage(int Width, int Height, byte[] Rgb)
{
    public static PngImage Load(string path) => Decode(File.ReadAllBytes(path));

    public static PngImage Decode(byte[] png)
    {
        var image = ImageResult.FromMemory(png, ColorComponents.RedGreenBlue);
        return new PngImage(image.Width, image.Height, image.Data);
    }
}
