using System;
using System.Buffers.Binary;
using System.IO;
using Microsoft.Win32.SafeHandles;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// A glTF file opened for import: a .gltf read whole; of a .glb only the header, the JSON chunk and the BIN chunk's header
/// (<see cref="Head"/>), the BIN chunk's data left in the file for <see cref="Read"/> to copy straight into the arrays that
/// keep it. A .glb is mostly binary data, and reading it whole first had cost a third of a cold import: the first touch of
/// a fresh array of the file's size (page faults) and one more copy of every byte.
/// </summary>
internal sealed class GltfSource : IDisposable
{
    private const uint GlbMagic = 0x46546C67; // "glTF"

    private readonly SafeFileHandle _handle;

    private GltfSource(SafeFileHandle handle, long length, byte[] head)
    {
        _handle = handle;
        Length = length;
        Head = head;
    }

    /// <summary>The file's length in bytes.</summary>
    public long Length { get; }

    /// <summary>The whole file (.gltf, or anything that does not start with the .glb magic), or a .glb's first 20 + JSON length + 8 bytes.</summary>
    public byte[] Head { get; }

    /// <summary>Checks the file (<see cref="Files.InputFile.Check"/>) and reads its head.</summary>
    /// <exception cref="IOException">Missing, not a regular file, over the mesh-file limit, or unreadable.</exception>
    /// <exception cref="UnauthorizedAccessException">Not readable by this process.</exception>
    public static GltfSource Open(string path, string what)
    {
        Files.InputFile.Check(path, Files.InputLimits.MeshFileBytes, what);
        SafeFileHandle handle = File.OpenHandle(path, FileMode.Open, FileAccess.Read, FileShare.Read);
        try
        {
            long length = RandomAccess.GetLength(handle);
            int headLength = (int)length; // ≤ the mesh-file limit, 1 GiB
            if (length >= 20)
            {
                Span<byte> header = stackalloc byte[20];
                ReadExactly(handle, 0, header);
                if (BinaryPrimitives.ReadUInt32LittleEndian(header) == GlbMagic)
                    headLength = (int)Math.Min(length, 28L + BinaryPrimitives.ReadUInt32LittleEndian(header[12..]));
            }
            byte[] head = GC.AllocateUninitializedArray<byte>(headLength); // filled whole below
            ReadExactly(handle, 0, head);
            return new GltfSource(handle, length, head);
        }
        catch
        {
            handle.Dispose();
            throw;
        }
    }

    /// <summary>A data file (an external .bin) opened without reading any of it.</summary>
    /// <exception cref="IOException">As <see cref="Open"/>.</exception>
    /// <exception cref="UnauthorizedAccessException">Not readable by this process.</exception>
    public static GltfSource OpenData(string path, string what)
    {
        Files.InputFile.Check(path, Files.InputLimits.MeshFileBytes, what);
        SafeFileHandle handle = File.OpenHandle(path, FileMode.Open, FileAccess.Read, FileShare.Read);
        try { return new GltfSource(handle, RandomAccess.GetLength(handle), []); }
        catch
        {
            handle.Dispose();
            throw;
        }
    }

    /// <summary>Fills <paramref name="destination"/> from the file at <paramref name="offset"/>.</summary>
    /// <exception cref="IOException">The file ended before (it changed while it was read).</exception>
    public void Read(long offset, Span<byte> destination) => ReadExactly(_handle, offset, destination);

    private static void ReadExactly(SafeFileHandle handle, long offset, Span<byte> destination)
    {
        while (!destination.IsEmpty)
        {
            int n = RandomAccess.Read(handle, destination, offset);
            if (n <= 0) throw new EndOfStreamException("the file is shorter than it was when it was opened");
            destination = destination[n..];
            offset += n;
        }
    }

    public void Dispose() => _handle.Dispose();
}
