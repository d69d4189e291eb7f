using System.Collections.Generic;
using XPrimeRay.SceneHost.Farm;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Farm;

/// <summary>Where a part's number comes from: flags first, then Slurm's array variables, then Kubernetes' completion index.</summary>
public class TaskSlotTests
{
    private static TaskSlot Resolve(int? index, int? count, params (string, string)[] env)
    {
        var map = new Dictionary<string, string>();
        foreach (var (k, v) in env) map[k] = v;
        return TaskSlot.Resolve(index, count, SplitMode.Tiles, n => map.GetValueOrDefault(n));
    }

    [Fact]
    public void SlurmArrayIndexIsCountedFromTheArraysFirstId() =>
        Assert.Equal(new TaskSlot(2, 4, SplitMode.Tiles),
            Resolve(null, null, ("SLURM_ARRAY_TASK_ID", "3"), ("SLURM_ARRAY_TASK_MIN", "1"), ("SLURM_ARRAY_TASK_COUNT", "4")));

    [Fact]
    public void KubernetesIndexTakesTheCountFromTheFlagOrTheVariable()
    {
        Assert.Equal(new TaskSlot(5, 8, SplitMode.Tiles), Resolve(null, 8, ("JOB_COMPLETION_INDEX", "5")));
        Assert.Equal(new TaskSlot(5, 8, SplitMode.Tiles), Resolve(null, null, ("JOB_COMPLETION_INDEX", "5"), (TaskSlot.CountVariable, "8")));
    }

    [Fact]
    public void FlagsWinOverTheEnvironment() =>
        Assert.Equal(new TaskSlot(1, 2, SplitMode.Tiles), Resolve(1, 2, ("SLURM_ARRAY_TASK_ID", "7"), ("SLURM_ARRAY_TASK_COUNT", "9")));

    [Fact]
    public void MissingOrBadValuesSayWhereTheyCameFrom()
    {
        Assert.Contains("--task-index", Assert.Throws<UsageException>(() => Resolve(null, 4)).Message);
        Assert.Contains("--task-count", Assert.Throws<UsageException>(() => Resolve(null, null, ("JOB_COMPLETION_INDEX", "1"))).Message);
        Assert.Contains("SLURM_ARRAY_TASK_ID='x'", Assert.Throws<UsageException>(() => Resolve(null, 2, ("SLURM_ARRAY_TASK_ID", "x"))).Message);
        Assert.Contains("got 4 from JOB_COMPLETION_INDEX", Assert.Throws<UsageException>(() => Resolve(null, 4, ("JOB_COMPLETION_INDEX", "4"))).Message);
    }

    [Theory]
    [InlineData(7, 3)]
    [InlineData(1080, 7)]
    [InlineData(5, 5)]
    public void RangesTileTheWholeExactlyOnce(int total, int count)
    {
        int next = 0;
        for (int i = 0; i < count; i++)
        {
            var r = PartRange.Of(i, count, total);
            Assert.Equal(next, r.Start);
            Assert.True(r.Length >= total / count && r.Length <= total / count + 1);
            next = r.End;
        }
        Assert.Equal(total, next);
    }
}
