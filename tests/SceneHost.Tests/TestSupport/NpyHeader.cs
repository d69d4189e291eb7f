using System;
using System.Buffers.Binary;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.RegularExpressions;

namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>
/// Test-side reader of a .npy v1.0 header, written from the NumPy format description (magic, version, little-endian
/// header length, Python dict literal), independent of the writer's code.
/// </summary>
internal sealed record NpyHeader(string Descr, bool FortranOrder, int[] Shape, int DataOffset)
{
    public static NpyHeader Parse(byte[] file)
    {
        if (file.Length < 10 || file[0] != 0x93 || Encoding.ASCII.GetString(file, 1, 5) != "NUMPY")
            throw new InvalidDataException("not a .npy file (bad magic)");
        if (file[6] != 1 || file[7] != 0) throw new InvalidDataException($"unexpected .npy version {file[6]}.{file[7]}");
        int headerLength = BinaryPrimitives.ReadUInt16LittleEndian(file.AsSpan(8));
        string dict = Encoding.ASCII.GetString(file, 10, headerLength);
        if (!dict.EndsWith('\n')) throw new InvalidDataException("header does not end in a newline");
        Match descr = Regex.Match(dict, @"'descr':\s*'([^']*)'");
        Match fortran = Regex.Match(dict, @"'fortran_order':\s*(True|False)");
        Match shape = Regex.Match(dict, @"'shape':\s*\(([^)]*)\)");
        if (!descr.Success || !fortran.Success || !shape.Success) throw new InvalidDataException("header dict lacks a key: " + dict);
        int[] dims = shape.Groups[1].Value.Split(',', StringSplitOptions.RemoveEmptyEntries | StringSplitOptions.TrimEntries)
            .Select(s => int.Parse(s, CultureInfo.InvariantCulture)).ToArray();
        return new NpyHeader(descr.Groups[1].Value, fortran.Groups[1].Value == "True", dims, 10 + headerLength);
    }

    public long ElementCount => Shape.Aggregate(1L, (a, d) => a * d);
}
