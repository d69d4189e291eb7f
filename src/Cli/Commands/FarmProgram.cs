using System;
using System.IO;

namespace XPrimeRay.Cli.Commands;

/// <summary>How a cluster task starts this same xprimeray: its apphost, or the dotnet host with its assembly.</summary>
internal static class FarmProgram
{
    public static string[] This()
    {
        string dll = typeof(FarmProgram).Assembly.Location;
        string? process = Environment.ProcessPath;
        if (process is not null && Path.GetFileNameWithoutExtension(process) == "xprimeray") return [process];
        string host = process is not null && Path.GetFileNameWithoutExtension(process) == "dotnet" ? process
            : Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") ?? "dotnet";
        return [host, dll];
    }
}
