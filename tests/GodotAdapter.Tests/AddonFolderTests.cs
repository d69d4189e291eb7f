using System;
using System.Collections.Generic;
using System.Diagnostics;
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
        string root = Repository.File("");
        List<string> links = Directory.Exists(Path.Combine(root, ".git")) || File.Exists(Path.Combine(root, ".git")) ? TrackedLinks(root) : LinksInTree(root);
        Assert.True(links.Count == 0, "symbolic links (a Windows checkout has none; copy the files instead): " + string.Join(", ", links));
    }

    /// <summary>What git tracks as a symbolic link (mode 120000), which a checkout without symlink support turns into a text file.</summary>
    private static List<string> TrackedLinks(string root)
    {
        var git = new ProcessStartInfo("git", ["-C", root, "ls-files", "--stage"]) { RedirectStandardOutput = true, UseShellExecute = false };
        using Process p = Process.Start(git)!;
        string[] lines = p.StandardOutput.ReadToEnd().Split('\n', StringSplitOptions.RemoveEmptyEntries);
        p.WaitForExit();
        Assert.Equal(0, p.ExitCode);
        return lines.Where(l => l.StartsWith("120000 ", StringComparison.Ordinal)).Select(l => l[(l.IndexOf('\t') + 1)..]).ToList();
    }

    /// <summary>Without git (a source archive): the links in the tree, build output left out.</summary>
    private static List<string> LinksInTree(string root)
    {
        var links = new List<string>();
        var pending = new Stack<DirectoryInfo>([new DirectoryInfo(root)]);
        while (pending.Count > 0)
            foreach (FileSystemInfo entry in pending.Pop().EnumerateFileSystemInfos())
            {
                if (entry.LinkTarget is not null) links.Add(Path.GetRelativePath(root, entry.FullName));
                else if (entry is DirectoryInfo d && d.Name is not ("bin" or "obj" or ".godot" or "artifacts")) pending.Push(d);
            }
        return links;
    }

    [Fact]
    public void PluginCfgCarriesThePackagesVersion()
    {
        // scripts/pack-addon.sh names the zip and the NuGet packages with the repository's version (Directory.Build.props).
        string cfg = File.ReadAllText(Repository.File(AddonScript.Folder + "/plugin.cfg"));
        string plugin = Regex.Match(cfg, "^version=\"(?<v>[^\"]*)\"", RegexOptions.Multiline).Groups["v"].Value;
        string packages = typeof(GodotSnapshotBuilder).Assembly.GetCustomAttribute<AssemblyInformationalVersionAttribute>()!.InformationalVersion;
        Assert.Equal(packages, plugin);
    }
}
