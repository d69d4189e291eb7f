using System;
using System.Linq;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Film;

public class FilmAovsTests
{
    /// <summary>Each declaration's kind matches the array the film really keeps, with the declared values per pixel.</summary>
    [Fact]
    public void EveryDeclarationMatchesTheFilmArray()
    {
        var film = new FilmBuffer(3, 2);
        foreach (FilmAov aov in FilmAovs.All)
        {
            Array data = aov.Data(film);
            Assert.True(data.GetType().GetElementType() == aov.ElementType, $"{aov.Name}: film holds {data.GetType().Name}, declared {aov.ElementType.Name}");
            Assert.Equal(3 * 2 * aov.Components, data.Length);
        }
    }

    [Fact]
    public void NamesAreUniqueAndLookupsRefuseUnknownNames()
    {
        Assert.Equal(FilmAovs.All.Count, FilmAovs.All.Select(a => a.Name).Distinct().Count());
        var e = Assert.Throws<ArgumentException>(() => FilmAovs.Get("depth"));
        Assert.Contains("unknown AOV 'depth'", e.Message);
        Assert.Contains("termination", e.Message);
    }

    /// <summary>Every enum value has exactly one meaning, in code order, and the termination AOV's text lists them all.</summary>
    [Fact]
    public void EveryTerminationCodeIsDescribedOnce()
    {
        var codes = Enum.GetValues<TerminationCode>();
        Assert.Equal(codes, TerminationCodes.All.Select(e => e.Code));
        string meaning = FilmAovs.Get("termination").Meaning;
        foreach (var e in TerminationCodes.All) Assert.Contains($"{(byte)e.Code} {e.Label}", meaning);
    }
}
