// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Jobs.JobHandle.html
namespace Unity.Jobs
{
    public struct JobHandle
    {
        internal ScheduledJob Job;

        /// <summary>Runs the job and every job it depends on, if they have not run yet, and returns when they have.</summary>
        public void Complete() => Job?.Complete();

        internal bool Includes(ScheduledJob job)
        {
            for (ScheduledJob j = Job; j != null; j = j.Dependency)
                if (j == job)
                    return true;
            return false;
        }
    }
}
