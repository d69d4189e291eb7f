using System;

namespace XPrimeRay.SceneHost.Tests.Farm;

/// <summary>
/// One single-node cluster for all the tests of a class: booting one costs seconds of daemon start-up and node
/// registration, and each test's jobs read and write only a folder of their own, so they cannot see each other's.
/// </summary>
public sealed class SlurmFixture : IDisposable
{
    internal SingleNodeSlurm? Cluster { get; }

    /// <summary>Why <see cref="Cluster"/> is null: the reason a test skips with.</summary>
    public string WhyNot { get; }

    public SlurmFixture()
    {
        Cluster = SingleNodeSlurm.Start(out string whyNot);
        WhyNot = whyNot;
    }

    public void Dispose() => Cluster?.Dispose();
}
