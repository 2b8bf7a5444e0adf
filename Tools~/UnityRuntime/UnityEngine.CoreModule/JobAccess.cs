namespace Unity.Collections
{
    /// <summary>Who holds a copy of a container: the main thread, or a job with the access its field declares.</summary>
    enum JobAccess
    {
        MainThread,
        ReadWrite,
        ReadOnly,
        WriteOnly,
    }
}
