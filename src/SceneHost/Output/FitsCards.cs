using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;

namespace XPrimeRay.SceneHost.Output;

/// <summary>
/// The 80-character header cards of a FITS header (FITS Standard 4.0, §4): fixed-format values, strings longer than a
/// card through the CONTINUE long-string convention, and the ESO HIERARCH convention for keywords longer than 8
/// characters. Text outside printable ASCII (which FITS headers cannot hold, line breaks included) and the backslash
/// itself are written as <c>\uXXXX</c>, so the text can be recovered exactly. HIERARCH keywords are written in upper case: readers (astropy, CFITSIO) match keywords without regard
/// to case by upper-casing the name they are asked for, so a lower-case HIERARCH keyword could not be looked up.
/// </summary>
public sealed class FitsCards
{
    private readonly List<string> _cards = [];

    /// <summary>The cards so far, each exactly 80 characters.</summary>
    public IReadOnlyList<string> Cards => _cards;

    /// <summary>A card already formatted (80 characters).</summary>
    internal void Raw(string card) => Add(card);

    public void Logical(string keyword, bool value, string? comment = null) => Fixed(keyword, value ? "T" : "F", comment);

    public void Integer(string keyword, long value, string? comment = null) => Fixed(keyword, value.ToString(CultureInfo.InvariantCulture), comment);

    public void Comment(string text)
    {
        string t = Printable(text);
        for (int i = 0; i < Math.Max(1, t.Length); i += 72) Add("COMMENT " + t.Substring(i, Math.Min(72, t.Length - i)));
    }

    /// <summary>A string value; a keyword of more than 8 characters (or not upper case) becomes an upper-case HIERARCH card.</summary>
    public void String(string keyword, string value)
    {
        bool plain = keyword.Length <= 8 && IsStandardKeyword(keyword);
        string prefix = plain ? keyword.PadRight(8) + "= " : "HIERARCH " + Printable(keyword).ToUpperInvariant() + " = ";
        if (prefix.Length > 70) throw new ArgumentException($"FITS keyword '{keyword}' is too long for a card.");
        string escaped = Printable(value);
        string quoted = escaped.Replace("'", "''");
        if (prefix.Length + quoted.Length + 2 <= 80)
        {
            Add(prefix + "'" + (plain ? quoted.PadRight(8) : quoted) + "'");
            return;
        }
        // CONTINUE: every piece but the last ends in '&' inside its quotes; a doubled quote is never split.
        int room = 80 - prefix.Length - 3;
        int at = 0;
        bool first = true;
        while (at < escaped.Length)
        {
            var piece = new StringBuilder();
            while (at < escaped.Length && piece.Length + (escaped[at] == '\'' ? 2 : 1) <= room)
            {
                piece.Append(escaped[at] == '\'' ? "''" : escaped[at].ToString());
                at++;
            }
            bool last = at >= escaped.Length;
            Add((first ? prefix : "CONTINUE  ") + "'" + piece + (last ? "" : "&") + "'");
            first = false;
            room = 80 - 10 - 3;
        }
    }

    /// <summary>The END card and blank cards up to a whole 2880-byte block, as ASCII bytes.</summary>
    public byte[] ToBlock()
    {
        var all = new StringBuilder();
        foreach (string c in _cards) all.Append(c);
        all.Append("END".PadRight(80));
        int blockChars = FitsWriter.BlockBytes;
        while (all.Length % blockChars != 0) all.Append(' ');
        return Encoding.ASCII.GetBytes(all.ToString());
    }

    private void Fixed(string keyword, string value, string? comment)
    {
        if (!IsStandardKeyword(keyword) || keyword.Length > 8) throw new ArgumentException($"'{keyword}' is not a FITS keyword.");
        string card = keyword.PadRight(8) + "= " + value.PadLeft(20);
        if (comment is not null) card += " / " + Printable(comment);
        Add(card);
    }

    private void Add(string card)
    {
        if (card.Length > 80) card = card[..80];
        _cards.Add(card.PadRight(80));
    }

    private static bool IsStandardKeyword(string k)
    {
        foreach (char c in k) if (!(c is >= 'A' and <= 'Z' or >= '0' and <= '9' or '-' or '_')) return false;
        return k.Length > 0;
    }

    private static string Printable(string text)
    {
        var sb = new StringBuilder(text.Length);
        foreach (char c in text)
            if (c is >= ' ' and <= '~' and not '\\') sb.Append(c);
            else sb.Append("\\u").Append(((int)c).ToString("X4", CultureInfo.InvariantCulture));
        return sb.ToString();
    }
}
