using System;
using XPrimeRay.SceneHost.Animation;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Animation;

public class FramePatternTests
{
    [Theory]
    [InlineData("shot.png", 7, "shot.0007.png")]
    [InlineData("out/shot.png", 1234, "out/shot.1234.png")]
    [InlineData("shot.png", 12345, "shot.12345.png")]          // wider than the padding: written in full
    [InlineData("shot.###.png", 7, "shot.007.png")]
    [InlineData("shot_##.exr", 3, "shot_03.exr")]
    [InlineData("a.b/steps.npy", 0, "a.b/steps.0000.npy")]     // a dot in the folder is not the extension
    [InlineData("frame", 2, "frame.0002")]
    public void NamesFollowThePattern(string path, int frame, string expected) => Assert.Equal(expected, FramePattern.Apply(path, frame));

    [Fact]
    public void TwoRunsOfHashesAreRefused() =>
        Assert.Contains("more than one run of '#'", Assert.Throws<ArgumentException>(() => FramePattern.Apply("s##.##.png", 1)).Message);

    [Theory]
    [InlineData("shot.png", "shot.%04d.png")]
    [InlineData("dir/s_###.png", "dir/s_%03d.png")]
    [InlineData("100%.png", "100%%.%04d.png")]
    public void FfmpegPatternNamesTheSameFiles(string path, string expected) => Assert.Equal(expected, FramePattern.FfmpegPattern(path));

    [Theory]
    [InlineData("1..96", 1, 96)]
    [InlineData("5", 5, 5)]
    [InlineData(" 0..0 ", 0, 0)]
    public void RangesParse(string text, int first, int last) => Assert.Equal(new FrameRange(first, last), FrameRange.Parse(text, out _));

    [Theory]
    [InlineData("9..3", "comes before the first")]
    [InlineData("1-9", "must be A..B")]
    [InlineData("-1..3", "must be A..B")]
    [InlineData("1..2..3", "must be A..B")]
    public void BadRangesSayWhy(string text, string message)
    {
        Assert.Null(FrameRange.Parse(text, out string? problem));
        Assert.Contains(message, problem);
    }
}
