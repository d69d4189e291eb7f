using System;
using System.Buffers.Binary;
using System.IO;
using System.Security.Cryptography;
using System.Text;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// The binary partial of one part (<c>.xpart</c>): the magic <c>XPRPART1</c>, then sections, each a name, the bytes per
/// value, the value count and the values in little-endian order. The sections and their order are set by
/// <see cref="PartRenderer"/> (docs/FARM.md); values are the renderer's own floats and doubles, bit for bit, so a merge
/// adds and copies exactly what one machine would have held. A SHA-256 of the whole file goes into the manifest.
/// </summary>
public static class PartFile
{
    public const string Extension = ".xpart";
    private static readonly byte[] Magic = "XPRPART1"u8.ToArray();

    /// <summary>Writes sections to a stream and hashes what it wrote.</summary>
    public sealed class Writer : IDisposable
    {
        private readonly Stream _stream;
        private readonly IncrementalHash _hash = IncrementalHash.CreateHash(HashAlgorithmName.SHA256);
        public long Bytes { get; private set; }

        public Writer(Stream stream) { _stream = stream; Put(Magic); }

        public void Section(string name, int elementBytes, ReadOnlySpan<byte> values)
        {
            if (!BitConverter.IsLittleEndian) throw new PlatformNotSupportedException("part files are written on little-endian machines only.");
            byte[] nameBytes = Encoding.ASCII.GetBytes(name);
            Span<byte> head = stackalloc byte[1 + 1 + 8];
            head[0] = (byte)nameBytes.Length;
            Put(head[..1]); Put(nameBytes);
            head[0] = (byte)elementBytes;
            BinaryPrimitives.WriteInt64LittleEndian(head[1..], values.Length / elementBytes);
            Put(head[..9]);
            Put(values);
        }

        /// <summary>The SHA-256 of everything written, lower-case hex.</summary>
        public string Sha256() => Convert.ToHexString(_hash.GetCurrentHash()).ToLowerInvariant();

        private void Put(ReadOnlySpan<byte> bytes) { _stream.Write(bytes); _hash.AppendData(bytes); Bytes += bytes.Length; }

        public void Dispose() => _hash.Dispose();
    }

    /// <summary>Reads sections in file order, hashing every byte, so the merge checks the file as it streams it.</summary>
    public sealed class Reader : IDisposable
    {
        private readonly Stream _stream;
        private readonly string _path;
        private readonly IncrementalHash _hash = IncrementalHash.CreateHash(HashAlgorithmName.SHA256);

        public Reader(string path)
        {
            _path = path;
            try { _stream = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.Read, 1 << 16); }
            catch (Exception e) when (e is IOException or UnauthorizedAccessException)
            { throw new UsageException($"cannot read part file '{path}': {e.Message}"); }
            Span<byte> magic = stackalloc byte[8];
            Fill(magic);
            if (!magic.SequenceEqual(Magic)) throw Damaged("it does not start with XPRPART1");
        }

        /// <summary>The next section's header, or null at the end of the file.</summary>
        public (string Name, int ElementBytes, long Count)? Next()
        {
            int first = _stream.ReadByte();
            if (first < 0) return null;
            _hash.AppendData([(byte)first]);
            byte[] name = new byte[first];
            Fill(name);
            Span<byte> head = stackalloc byte[9];
            Fill(head);
            return (Encoding.ASCII.GetString(name), head[0], BinaryPrimitives.ReadInt64LittleEndian(head[1..]));
        }

        /// <summary>Reads exactly <paramref name="target"/>.Length bytes of the current section's values.</summary>
        public void Fill(Span<byte> target)
        {
            int done = 0;
            while (done < target.Length)
            {
                int n = _stream.Read(target[done..]);
                if (n == 0) throw Damaged("it ends in the middle of a section");
                done += n;
            }
            _hash.AppendData(target);
        }

        public string Sha256() => Convert.ToHexString(_hash.GetCurrentHash()).ToLowerInvariant();

        public UsageException Damaged(string why) =>
            new($"part file '{_path}' is damaged ({why}); render that part again (its manifest is rewritten when it completes).");

        public void Dispose() { _stream.Dispose(); _hash.Dispose(); }
    }
}
