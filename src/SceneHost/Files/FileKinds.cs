using System;
using System.IO;
using System.Runtime.InteropServices;

namespace XPrimeRay.SceneHost.Files;

/// <summary>
/// Tells regular files from pipes, devices and sockets without opening them (opening a FIFO blocks until a writer
/// appears, and reading /dev/zero never ends). .NET's managed file API reports every non-directory as "Normal", so on
/// Unix this asks the runtime's own native shim (libSystem.Native, shipped with every .NET runtime) for stat(2)'s mode.
/// </summary>
public static class FileKinds
{
    // stat(2) file-type bits; .NET's shim passes st_mode through unchanged (it asserts these values at build time).
    private const int TypeMask = 0xF000, Fifo = 0x1000, Character = 0x2000, Directory = 0x4000, Block = 0x6000,
        Regular = 0x8000, Link = 0xA000, Socket = 0xC000;

    // The shim's FileStatus starts with int32 Flags and int32 Mode; the rest of it (under 200 bytes in every runtime
    // so far) is never read, only given room.
    private const int StatBufferBytes = 512;

    [DllImport("libSystem.Native", EntryPoint = "SystemNative_Stat", SetLastError = true)]
    private static extern int NativeStat([MarshalAs(UnmanagedType.LPUTF8Str)] string path, byte[] status);

    private static bool _nativeMissing;

    /// <summary>The kind of file <paramref name="path"/> names, following symbolic links.</summary>
    public static FileKind Of(string path)
    {
        if (!OperatingSystem.IsWindows() && !_nativeMissing)
        {
            try
            {
                byte[] status = new byte[StatBufferBytes];
                if (NativeStat(path, status) != 0) return Managed(path);
                return (BitConverter.ToInt32(status, 4) & TypeMask) switch
                {
                    Regular => FileKind.Regular,
                    Directory => FileKind.Directory,
                    Fifo => FileKind.Fifo,
                    Character => FileKind.CharacterDevice,
                    Block => FileKind.BlockDevice,
                    Socket => FileKind.Socket,
                    Link => FileKind.Other, // stat follows links, so this cannot happen; never call it regular
                    _ => FileKind.Other,
                };
            }
            catch (Exception e) when (e is DllNotFoundException or EntryPointNotFoundException)
            {
                // A runtime without the shim: fall back to what the managed API can tell (files and folders only).
                _nativeMissing = true;
            }
        }
        return Managed(path);
    }

    /// <summary>"a FIFO (named pipe)", "a character device", … for messages.</summary>
    public static string Describe(FileKind kind) => kind switch
    {
        FileKind.Missing => "missing",
        FileKind.Regular => "a regular file",
        FileKind.Directory => "a folder",
        FileKind.Fifo => "a FIFO (named pipe)",
        FileKind.CharacterDevice => "a character device",
        FileKind.BlockDevice => "a block device",
        FileKind.Socket => "a socket",
        _ => "not a regular file",
    };

    private static FileKind Managed(string path) =>
        System.IO.Directory.Exists(path) ? FileKind.Directory : File.Exists(path) ? FileKind.Regular : FileKind.Missing;
}
