using System;
using System.IO;

namespace XPrimeRay.GodotAdapter.Tests.NodeReference;

/// <summary>Files of the repository the test runs in.</summary>
internal static class Repository
{
    public static string File(string relative)
    {
        for (DirectoryInfo? dir = new(AppContext.BaseDirectory); dir is not null; dir = dir.Parent)
            if (System.IO.File.Exists(Path.Combine(dir.FullName, "xPRIMEray.slnx")))
                return Path.Combine(dir.FullName, relative);
        throw new InvalidOperationException("Repository root (xPRIMEray.slnx) not found above " + AppContext.BaseDirectory);
    }
}
