using System.Text;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>Job names that every scheduler accepts.</summary>
public static class FarmNames
{
    /// <summary>
    /// <paramref name="text"/> as a DNS-1123 label (lower-case letters, digits and inner '-'), at most 40 characters so that
    /// Kubernetes' "-render"/"-merge" suffixes and its pod-name suffixes stay within the 63-character limit.
    /// </summary>
    public static string Label(string text)
    {
        var sb = new StringBuilder();
        foreach (char c in text.ToLowerInvariant()) sb.Append(char.IsAsciiLetterOrDigit(c) ? c : '-');
        string name = sb.ToString().Trim('-');
        if (name.Length == 0) name = "render";
        return name.Length > 40 ? name[..40].TrimEnd('-') : name;
    }
}
