using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Text.RegularExpressions;
using XPrimeRay.GodotAdapter.Tests.NodeReference;
using Xunit;

namespace XPrimeRay.GodotAdapter.Tests;

/// <summary>The addon is a plain folder that any checkout has (a Windows one included) and that a zip can carry.</summary>
public class AddonFolderTests
{
    [Fact]
    public void TheAddonIsARealFolderAndTheRepositoryHoldsNoSymbolicLink()
    {
        string addon = Repository.File(AddonScript.Folder);
        Assert.True(Directory.Exists(addon), $"{AddonScript.Folder} is missing");
        Assert.Null(new DirectoryInfo(addon).LinkTarget);
        Assert.True(File.Exists(Path.Combine(addon, "plugin.cfg")));
        var links = new List<string>();
        string root = Repository.File("");
        var pending = new Stack<DirectoryInfo>([new DirectoryInfo(root)]);
        while (pending.Count > 0)
            foreach (FileSystemInfo entry in pending.Pop().EnumerateFileSystemInfos())
            {
                if (entry.LinkTarget is not null) links.Add(Path.GetRelativePath(root, entry.FullName));
                else if (entry is DirectoryInfo d && d.Name is not (".git" or "bin" or "obj" or ".godot" or "artifacts" or "TestResults")) pending.Push(d);
            }
        Assert.True(links.Count == 0, "symbolic links (a Windows checkout has none; copy the files instead): " + string.Join(", ", links));
    }

    [Fact]
    public void PluginCfgCarriesThePackagesVersion()
    {
        // scripts/pack-addon.sh names the zip and the NuGet packages with the repository's version (Directory.Build.props).
        string cfg = File.ReadAllText(Repository.File(AddonScript.Folder + "/plugin.cfg"));
        string plugin = Regex.Match(cfg, "^version=\"(?<v>[^\"]*)\"", RegexOptions.Multiline).Groups["v"].Value;
        string packages = typeof(SnapshotBuilder).Assembly.GetCustomAttribute<AssemblyInformationalVersionAttribute>()!.InformationalVersion;
        Assert.Equal(packages, plugin);
    }
}
