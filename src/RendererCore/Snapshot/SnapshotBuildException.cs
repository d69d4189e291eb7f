using System;

namespace XPrimeRay.RendererCore.Snapshot;

/// <summary>A scene description that cannot become a snapshot; the message names the entity and the fix.</summary>
public sealed class SnapshotBuildException : Exception
{
    public string EntityPath { get; }
    public SnapshotBuildException(string entityPath, string message) : base($"{entityPath}: {message}") { EntityPath = entityPath; }
}
