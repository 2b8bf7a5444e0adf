// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Jobs.IJobParallelForExtensions.Schedule.html
using System;
using System.Runtime.CompilerServices;
using System.Threading.Tasks;

namespace Unity.Jobs
{
    public static class IJobParallelForExtensions
    {
        /// <summary>
        /// Schedules Execute(i) for every i in [0, arrayLength), in batches of innerloopBatchCount
        /// indices run on the thread pool; each batch may write its own indices only.
        /// </summary>
        public static JobHandle Schedule<T>(this T jobData, int arrayLength, int innerloopBatchCount, JobHandle dependsOn = default)
            where T : struct, IJobParallelFor
        {
            if (arrayLength < 0)
                throw new ArgumentOutOfRangeException(nameof(arrayLength), arrayLength, "the number of iterations must be >= 0");
            if (innerloopBatchCount <= 0)
                throw new ArgumentOutOfRangeException(nameof(innerloopBatchCount), innerloopBatchCount, "the batch size must be >= 1");
            long begun = StandInAllocations.Begin();
            JobHandle handle = ScheduleBatches(jobData, arrayLength, innerloopBatchCount, dependsOn);
            StandInAllocations.End(begun);
            return handle;
        }

        // Apart from Schedule: the closure's captures are allocated on entry, inside the span StandInAllocations counts.
        static JobHandle ScheduleBatches<T>(T jobData, int arrayLength, int innerloopBatchCount, JobHandle dependsOn)
            where T : struct, IJobParallelFor
        {
            JobFields fields = JobFields.Of(typeof(T));
            object scheduled = jobData;
            return ScheduledJob.Schedule(typeof(T).Name, scheduled, fields, dependsOn, job =>
            {
                int batches = (arrayLength + innerloopBatchCount - 1) / innerloopBatchCount;
                Parallel.For(0, batches, batch =>
                {
                    int begin = batch * innerloopBatchCount;
                    int end = Math.Min(begin + innerloopBatchCount, arrayLength);
                    var copy = (IJobParallelFor)fields.ForJob(job.Name, RuntimeHelpers.GetObjectValue(scheduled), begin, end - 1);
                    StandInAllocations.Execute(copy, begin, end);
                });
            });
        }
    }
}
