// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Jobs.IJobExtensions.Schedule.html
using System.Runtime.CompilerServices;

namespace Unity.Jobs
{
    public static class IJobExtensions
    {
        /// <summary>Schedules Execute() to run once, on one thread, after dependsOn.</summary>
        public static JobHandle Schedule<T>(this T jobData, JobHandle dependsOn = default) where T : struct, IJob
        {
            long begun = StandInAllocations.Begin();
            JobHandle handle = ScheduleOnce(jobData, dependsOn);
            StandInAllocations.End(begun);
            return handle;
        }

        // Apart from Schedule: the closure's captures are allocated on entry, inside the span StandInAllocations counts.
        static JobHandle ScheduleOnce<T>(T jobData, JobHandle dependsOn) where T : struct, IJob
        {
            JobFields fields = JobFields.Of(typeof(T));
            // Boxed here: the job runs on the values it had when scheduled, as in Unity.
            object scheduled = jobData;
            return ScheduledJob.Schedule(typeof(T).Name, scheduled, fields, dependsOn, job =>
            {
                object copy = fields.ForJob(job.Name, RuntimeHelpers.GetObjectValue(scheduled), 0, int.MaxValue);
                StandInAllocations.Execute((IJob)copy);
            });
        }
    }
}
