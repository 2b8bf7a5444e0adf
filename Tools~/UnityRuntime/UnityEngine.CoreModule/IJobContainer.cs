namespace Unity.Collections
{
    /// <summary>What the job scheduler needs of a native container held in a job's field.</summary>
    interface IJobContainer
    {
        bool IsCreated { get; }
        int Length { get; }
        ContainerSafety Safety { get; }

        /// <summary>A copy for one job: its access, and the only indices it may touch when it writes.</summary>
        object ForJob(string job, JobAccess access, int minIndex, int maxIndex);
    }
}
