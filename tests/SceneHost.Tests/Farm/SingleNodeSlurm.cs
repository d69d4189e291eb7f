using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Net;
using System.Net.Sockets;
using System.Runtime.InteropServices;
using System.Threading;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Farm;

/// <summary>
/// A throw-away Slurm cluster of one node on localhost: its own munged (fresh key, private socket), slurmctld and slurmd
/// on free ports, all state in a temporary folder, configured by a generated slurm.conf. <see cref="Start"/> says why it
/// could not start instead of throwing, so the test can skip with that reason. Dispose stops exactly the daemons it
/// started (by their pid files).
/// </summary>
internal sealed class SingleNodeSlurm : IDisposable
{
    public string Folder { get; }
    public string Conf => Path.Combine(Folder, "slurm.conf");
    private readonly Dictionary<string, string> _tools;

    private SingleNodeSlurm(string folder, Dictionary<string, string> tools) { Folder = folder; _tools = tools; }

    [DllImport("libc")] private static extern uint geteuid();

    /// <summary>A running cluster, or null and why not.</summary>
    public static SingleNodeSlurm? Start(out string whyNot)
    {
        whyNot = "";
        if (!OperatingSystem.IsLinux()) { whyNot = "Slurm runs on Linux only"; return null; }
        var tools = new Dictionary<string, string>();
        foreach (string tool in new[] { "munged", "slurmctld", "slurmd", "sbatch", "scontrol", "sinfo" })
        {
            string? path = Find(tool);
            if (path is null) { whyNot = $"'{tool}' is not installed (Debian: apt-get install slurm-wlm munge)"; return null; }
            tools[tool] = path;
        }
        if (geteuid() != 0) { whyNot = "slurmd must run as root to start jobs as the submitting user; run the tests as root (CI does)"; return null; }
        string folder = Path.Combine("/tmp", "xpr-slurm-" + Guid.NewGuid().ToString("N")[..8]); // short: unix socket paths are limited to 107 bytes
        Directory.CreateDirectory(folder);
        var cluster = new SingleNodeSlurm(folder, tools);
        try
        {
            whyNot = cluster.Boot();
            if (whyNot.Length == 0) return cluster;
        }
        catch (Exception e) { whyNot = "could not start: " + e.Message; }
        cluster.Dispose();
        return null;
    }

    [System.Runtime.Versioning.SupportedOSPlatform("linux")]
    private string Boot()
    {
        string munge = Path.Combine(Folder, "munge");
        Directory.CreateDirectory(munge);
        File.SetUnixFileMode(munge, UnixFileMode.UserRead | UnixFileMode.UserWrite | UnixFileMode.UserExecute);
        string key = Path.Combine(munge, "key");
        File.WriteAllBytes(key, System.Security.Cryptography.RandomNumberGenerator.GetBytes(1024));
        File.SetUnixFileMode(key, UnixFileMode.UserRead | UnixFileMode.UserWrite);
        var (code, output) = Run(_tools["munged"], "--force", "--socket=" + Socket, "--key-file=" + key, "--pid-file=" + Path.Combine(munge, "pid"),
            "--log-file=" + Path.Combine(munge, "log"), "--seed-file=" + Path.Combine(munge, "seed"));
        if (code != 0) return "munged did not start: " + output;

        Directory.CreateDirectory(Path.Combine(Folder, "state"));
        Directory.CreateDirectory(Path.Combine(Folder, "spool"));
        string host = Dns.GetHostName().Split('.')[0];
        File.WriteAllText(Conf, string.Join("\n",
        [
            "ClusterName=xprtest", $"SlurmctldHost={host}(127.0.0.1)", $"SlurmctldPort={FreePort()}", $"SlurmdPort={FreePort()}",
            "AuthType=auth/munge", $"AuthInfo=socket={Socket}", "CredType=cred/munge", "SlurmUser=root", "SlurmdUser=root",
            $"StateSaveLocation={Folder}/state", $"SlurmdSpoolDir={Folder}/spool",
            $"SlurmctldPidFile={Folder}/slurmctld.pid", $"SlurmdPidFile={Folder}/slurmd.pid",
            $"SlurmctldLogFile={Folder}/slurmctld.log", $"SlurmdLogFile={Folder}/slurmd.log",
            "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none", "SelectType=select/cons_tres", "SelectTypeParameters=CR_Core",
            "SchedulerParameters=sched_interval=1", "ReturnToService=2", "MpiDefault=none",
            "JobAcctGatherType=jobacct_gather/none", "AccountingStorageType=accounting_storage/none",
            $"NodeName={host} NodeAddr=127.0.0.1 CPUs={Math.Min(4, Environment.ProcessorCount)} State=UNKNOWN",
            $"PartitionName=test Nodes={host} Default=YES MaxTime=INFINITE State=UP", "",
        ]));
        (code, output) = Run(_tools["slurmctld"], "-c");
        if (code != 0) return "slurmctld did not start: " + output + Tail("slurmctld.log");
        (code, output) = Run(_tools["slurmd"]);
        if (code != 0) return "slurmd did not start: " + output + Tail("slurmd.log");
        var clock = Stopwatch.StartNew();
        while (clock.Elapsed < TimeSpan.FromSeconds(30))
        {
            var (_, state) = Run(_tools["sinfo"], "-h", "-o", "%T");
            if (state.Trim() == "idle") return "";
            Thread.Sleep(500);
        }
        return "the node did not become idle within 30 s" + Tail("slurmd.log") + Tail("slurmctld.log");
    }

    private string Socket => Path.Combine(Folder, "munge", "sock");

    /// <summary>Runs a command with this cluster's SLURM_CONF; its exit code and output (stdout then stderr).</summary>
    public (int Code, string Output) Run(string program, params string[] args)
    {
        var start = new ProcessStartInfo(_tools.GetValueOrDefault(program, program)) { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        foreach (string a in args) start.ArgumentList.Add(a);
        start.Environment["SLURM_CONF"] = Conf;
        using var p = Process.Start(start)!;
        var stdout = p.StandardOutput.ReadToEndAsync();
        string stderr = p.StandardError.ReadToEnd();
        if (!p.WaitForExit(60_000)) { p.Kill(); return (-1, "timed out"); }
        return (p.ExitCode, stdout.Result + stderr);
    }

    /// <summary>Waits until job <paramref name="id"/> has ended; its final JobState.</summary>
    public string WaitForJob(string id, TimeSpan timeout)
    {
        var clock = Stopwatch.StartNew();
        string state = "";
        while (clock.Elapsed < timeout)
        {
            var (_, text) = Run("scontrol", "show", "job", id);
            state = text.Split([' ', '\n'], StringSplitOptions.RemoveEmptyEntries).FirstOrDefault(w => w.StartsWith("JobState=", StringComparison.Ordinal))?["JobState=".Length..] ?? "";
            if (state is "COMPLETED" or "FAILED" or "CANCELLED" or "TIMEOUT" or "NODE_FAIL" or "OUT_OF_MEMORY") return state;
            Thread.Sleep(500);
        }
        return "still " + state + " after " + timeout.TotalSeconds + " s";
    }

    /// <summary>The <c>--program</c> options that make a generated job run this build's <c>xprimeray</c>.</summary>
    public static string[] ProgramOptions =>
        ["--program", Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") ?? "dotnet", "--program", Path.Combine(AppContext.BaseDirectory, "xprimeray.dll")];

    /// <summary>
    /// Runs a generated submit script and waits for the job whose id <paramref name="jobId"/> picks from the words it
    /// printed; fails, with the daemon's and the jobs' logs (the <c>*.log</c> files in <paramref name="logFolder"/>), unless
    /// the job completed.
    /// </summary>
    public void SubmitAndAwait(string script, Func<string[], string> jobId, string logFolder)
    {
        var (code, output) = Run("/bin/bash", script);
        Assert.True(code == 0, output);
        string id = jobId(output.Trim().Split(' '));
        string state = WaitForJob(id, TimeSpan.FromMinutes(4));
        Assert.True(state == "COMPLETED", $"job {id}: {state}\n{output}{Tail("slurmd.log")}\n" +
            string.Join("\n", Directory.GetFiles(logFolder, "*.log").Select(f => $"--- {f} ---\n{File.ReadAllText(f)}")));
    }

    public string Tail(string log)
    {
        string path = Path.Combine(Folder, log);
        return File.Exists(path) ? $"\n--- {log} ---\n" + string.Join("\n", File.ReadAllLines(path).TakeLast(15)) : "";
    }

    private static int FreePort()
    {
        var listener = new TcpListener(IPAddress.Loopback, 0);
        listener.Start();
        int port = ((IPEndPoint)listener.LocalEndpoint).Port;
        listener.Stop();
        return port;
    }

    private static string? Find(string tool) =>
        (Environment.GetEnvironmentVariable("PATH") ?? "").Split(':').Concat(["/usr/sbin", "/usr/bin", "/sbin"])
            .Select(d => Path.Combine(d, tool)).FirstOrDefault(File.Exists);

    public void Dispose()
    {
        if (File.Exists(Conf)) Run("scontrol", "shutdown");
        foreach (string pidFile in new[] { "slurmd.pid", "slurmctld.pid", "munge/pid" })
            StopPid(Path.Combine(Folder, pidFile));
        try { Directory.Delete(Folder, recursive: true); } catch (IOException) { } catch (UnauthorizedAccessException) { }
    }

    /// <summary>Ends the daemon named by a pid file this cluster wrote, if it is still running after a grace period.</summary>
    private static void StopPid(string pidFile)
    {
        if (!File.Exists(pidFile) || !int.TryParse(File.ReadAllText(pidFile).Trim(), out int pid)) return;
        try
        {
            using var p = Process.GetProcessById(pid);
            if (!p.WaitForExit(5000)) { p.Kill(); p.WaitForExit(5000); }
        }
        catch (ArgumentException) { } // already gone
        catch (InvalidOperationException) { }
    }
}
