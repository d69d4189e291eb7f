using System;
using XPrimeRay.Cli;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary>A bug reaches the user as one paragraph naming the root cause, not as a stack trace.</summary>
public class InternalErrorTests
{
    [Fact]
    public void NamesTheInnermostCauseWithoutAStackTrace()
    {
        Exception thrown;
        try { throw new TypeInitializationException("ILGPU.Context", new PlatformNotSupportedException("Dynamic code generation is not supported")); }
        catch (Exception e) { thrown = e; }

        string message = ErrorReporting.InternalError(thrown);

        Assert.StartsWith("internal error (a bug in xPRIMEray, please report it): PlatformNotSupportedException: Dynamic code generation is not supported", message);
        Assert.Contains("XPRIMERAY_DEBUG=1", message);
        Assert.DoesNotContain(" at ", message);
    }
}
