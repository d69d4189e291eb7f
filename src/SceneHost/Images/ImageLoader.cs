using System;
using System.IO;
using StbImageSharp;
using XPrimeRay.SceneHost.Files;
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
            data = InputFile.ReadAllBytes(path, InputLimits.ImageFileBytes, "image");
        }
        catch (Exception ex) when (ex is FileNotFoundException or DirectoryNotFoundException)
        {
            throw new ImageLoadException(path, "file not found", ex);
        }
        catch (InputFileException ex)
        {
            throw new ImageLoadException(path, ex.Message, ex);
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
                return RequireFinite(PfmReader.Decode(data), nameForErrors);
            if (RadianceHdrReader.LooksLikeRadiance(data))
                return RequireFinite(RadianceHdrReader.Decode(data), nameForErrors);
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
            throw new ImageLoadException(nameForErrors, $"not a decodable image ({MessageText.OneLine(ex.Message.TrimEnd('\0'))})", ex);
        }
    }

    /// <summary>
    /// A float image's samples must all be finite: one NaN or infinity in a sky would spread through every pixel that
    /// samples it, filtered or averaged, and the render would report NaN pixels far from the cause.
    /// </summary>
    private static LinearRgbImage RequireFinite(LinearRgbImage image, string name)
    {
        float[] p = image.Pixels;
        for (int i = 0; i < p.Length; i++)
        {
            if (float.IsFinite(p[i])) continue;
            int pixel = i / 3;
            string channel = "RGB"[i % 3].ToString();
            throw new ImageLoadException(name, string.Create(System.Globalization.CultureInfo.InvariantCulture,
                $"sample {channel} of pixel ({pixel % image.Width}, {pixel / image.Width}) (column, row from the top left) is {p[i]}; every sample must be finite"));
        }
        return image;
    }

    private static LinearRgbImage DecodeLdr(byte[] data)
    {
        // The header's size before the decoder allocates for it: a few bytes can claim a 65535 × 65535 image.
        using (var header = new MemoryStream(data, writable: false))
        {
            ImageInfo? info = ImageInfo.FromStream(header);
            if (info is { } i && (long)i.Width * i.Height > InputLimits.ImagePixels)
                throw new FormatException($"the image is {i.Width}x{i.Height}, more than the {InputLimits.ImagePixels} pixels an image may have");
        }
        var image = ImageResult.FromMemory(data, ColorComponents.RedGreenBlue);
        byte[] encoded = image.Data;
        float[] pixels = new float[encoded.Length];
        float[] table = SrgbToLinear8;
        for (int i = 0; i < encoded.Length; i++)
            pixels[i] = table[encoded[i]];
        return new LinearRgbImage(pixels, image.Width, image.Height);
    }

    private static float[] BuildSrgbTable()
    {
        float[] table = new float[256];
        for (int k = 0; k < 256; k++)
            table[k] = (float)SrgbTransfer.Eotf(k / 255.0);
        return table;
    }
}
