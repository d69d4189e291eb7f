using System;
using XPrimeRay.SceneHost.Images;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Meshes;

/// <summary>What tex2x2.png (make_fixtures.py) must decode to: red, green / blue, sRGB grey 128, in linear light.</summary>
internal static class TextureOracle
{
    public static void AssertIsTex2x2(LinearRgbImage image)
    {
        Assert.Equal((2, 2), (image.Width, image.Height));
        // IEC 61966-2-1 EOTF of 128/255, evaluated here independently of SrgbTransfer.
        float grey = (float)Math.Pow((128 / 255.0 + 0.055) / 1.055, 2.4);
        float[] expected = [1, 0, 0, 0, 1, 0, 0, 0, 1, grey, grey, grey];
        // 1e-6: the loader's table holds the same EOTF in float; only float rounding may differ.
        for (int i = 0; i < expected.Length; i++) Assert.Equal(expected[i], image.Pixels[i], 1e-6f);
    }
}
