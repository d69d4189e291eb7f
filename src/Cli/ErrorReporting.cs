using System;
using System.IO;
using XPrimeRay.RendererCore.Fields.Expressions;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.SceneHost;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.SceneFile;

namespace XPrimeRay.Cli;

/// <summary>Turns failures into one clear message on stderr and an exit code.</summary>
internal static class ErrorReporting
{
    public static int Run(Func<int> action)
    {
        try
        {
            return action();
        }
        catch (SceneFileException e) { return Fail(e.Message, ExitCodes.BadInput); }
        catch (SnapshotBuildException e) { return Fail($"error: {e.Message}", ExitCodes.BadInput); }
        catch (UsageException e) { return Fail($"error: {e.Message}", ExitCodes.BadInput); }
        catch (ExpressionException e) { return Fail($"error: {e.Message}", ExitCodes.BadInput); }
        catch (ImageLoadException e) { return Fail($"error: {e.Message}", ExitCodes.BadInput); }
        catch (FileNotFoundException e) { return Fail($"error: {e.Message}", ExitCodes.BadInput); }
        catch (OutputException e) { return Fail($"error: {e.Message}", ExitCodes.OutputError); }
        catch (XPrimeRay.RendererCore.Config.ConfigRefusedException e) { return Fail($"error: {e.Message}", ExitCodes.BadInput); }
        catch (XPrimeRay.RendererCore.Film.RayLaneSwitchException e) { return Fail($"error: {e.Message}", ExitCodes.BadInput); }
        catch (Exception e) { return Fail(InternalError(e), ExitCodes.InternalError); }
    }

    /// <summary>
    /// A bug, said in one paragraph: the innermost exception's type and message, and how to get the stack trace
    /// (<c>XPRIMERAY_DEBUG=1</c>) for a report, which is not shown by default.
    /// </summary>
    internal static string InternalError(Exception e)
    {
        if (Environment.GetEnvironmentVariable("XPRIMERAY_DEBUG") == "1") return $"internal error: {e}";
        Exception inner = e;
        while (inner.InnerException is not null) inner = inner.InnerException;
        return $"internal error (a bug in xPRIMEray, please report it): {inner.GetType().Name}: {inner.Message}" +
               Environment.NewLine + "  rerun with XPRIMERAY_DEBUG=1 for the stack trace";
    }

    private static int Fail(string message, int code)
    {
        Console.Error.WriteLine(message);
        return code;
    }
}
