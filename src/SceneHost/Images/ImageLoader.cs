using System;
using System.IO;
using StbImageSharp;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Images;

/// <summary>
/// Loads background/texture images into linear float RGB. Radiance .hdr and .pfm (own decoders) are taken as linear;
/// every 8-bit format StbImageSharp decodes (PNG, JPEG, BMP, TGA, GIF, PSD) is taken as sRGB-encoded
/// and decoded with the exact IEC 61966-2-1 EOTF. Alpha is dropped; greyscale is replicated to RGB.
/// The format is recognised from the file's content, not its extension.
/// </summary>
public static class ImageLoader
{
    // sRGB decode of every 8-bit code value, so loading is a table lookup per channel.
    private static readonly float[] SrgbToLinear8 = BuildSrgbTable();

    /// <summary>Reads and decodes the image at <paramref name="path"/>.</summary>
    /// <exception cref="ImageLoadException">The file is missing, unreadable, empty or not a decodable image.</exception>
    public static LinearRgbImage Load(string path)
    {
        if (string.IsNullOrWhiteSpace(path))
            throw new ImageLoadException(path ?? string.Empty, "no path given");
        byte[] data;
        try
        {
            data = File.ReadAllBytes(path);
        }
        catch (Exception ex) when (ex is FileNotFoundException or DirectoryNotFoundException)
        {
            throw new ImageLoadException(path, "file not found", ex);
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException or ArgumentException or NotSupportedException)
        {
            throw new ImageLoadException(path, $"file could not be read ({ex.Message})", ex);
        }
        return Decode(data, path);
    }

    /// <summary>Decodes in-memory file contents; <paramref name="nameForErrors"/> is used in exception messages.</summary>
    /// <exception cref="ImageLoadException">Empty or undecodable data.</exception>
    public static LinearRgbImage Decode(byte[] data, string nameForErrors = "<memory>")
    {
        ArgumentNullException.ThrowIfNull(data);
        if (data.Length == 0)
            throw new ImageLoadException(nameForErrors, "file is empty");
        try
        {
            if (PfmReader.LooksLikePfm(data))
                return PfmReader.Decode(data);
            if (RadianceHdrReader.LooksLikeRadiance(data))
                return RadianceHdrReader.Decode(data);
            return DecodeLdr(data);
        }
        catch (ImageLoadException)
        {
            throw;
        }
        catch (Exception ex) when (ex is InvalidOperationException or FormatException or ArgumentException
                                       or IndexOutOfRangeException or NotSupportedException)
        {
            // StbImageSharp reports corrupt or unknown data as InvalidOperationException with stb's reason text,
            // and can run off the end of a truncated buffer.
            throw new ImageLoadException(nameForErrors, $"not a decodable image ({ex.Message})", ex);
        }
    }

    private static LinearRgbImage DecodeLdr(byte[] data)
    {
        ImageResult image = ImageResult.FromMemory(data, ColorComponents.RedGreenBlue);
        byte[] encoded = image.Data;
        var pixels = new float[encoded.Length];
        float[] table = SrgbToLinear8;
        for (int i = 0; i < encoded.Length; i++)
            pixels[i] = table[encoded[i]];
        return new LinearRgbImage(pixels, image.Width, image.Height);
    }

    private static float[] BuildSrgbTable()
    {
        var table = new float[256];
        for (int k = 0; k < 256; k++)
            table[k] = (float)SrgbTransfer.Eotf(k / 255.0);
        return table;
    }
}
