// Not part of Unity: Unity's native job scheduler allocates no managed memory to schedule and run a job, this stand-in
// does (the boxed job and its per-batch copies, the safety records, the thread pool's tasks). It counts its own bytes
// here so that a test can tell them from its caller's, and counts apart what the jobs' Execute calls allocate.
using System;
using System.Threading;

namespace Unity.Jobs
{
    static class StandInAllocations
    {
        static long own, jobs;
        [ThreadStatic] static long jobsOnThisThread;

        /// <summary>Bytes the stand-in allocated on the threads that scheduled or completed jobs, Execute calls left out.</summary>
        public static long Own => Interlocked.Read(ref own);

        /// <summary>Bytes the jobs' Execute calls allocated, on every thread.</summary>
        public static long Jobs => Interlocked.Read(ref jobs);

        /// <summary>Opens a span of the stand-in's own work on this thread.</summary>
        public static long Begin() => GC.GetAllocatedBytesForCurrentThread() - jobsOnThisThread;

        public static void End(long begun) => Interlocked.Add(ref own, GC.GetAllocatedBytesForCurrentThread() - jobsOnThisThread - begun);

        /// <summary>Runs a job's Execute calls, counting what they allocate as the job's.</summary>
        public static void Execute<T>(T job, int begin, int end) where T : IJobParallelFor
        {
            long before = GC.GetAllocatedBytesForCurrentThread();
            for (int i = begin; i < end; i++)
                job.Execute(i);
            Executed(GC.GetAllocatedBytesForCurrentThread() - before);
        }

        public static void Execute(IJob job)
        {
            long before = GC.GetAllocatedBytesForCurrentThread();
            job.Execute();
            Executed(GC.GetAllocatedBytesForCurrentThread() - before);
        }

        static void Executed(long bytes)
        {
            jobsOnThisThread += bytes;
            Interlocked.Add(ref jobs, bytes);
        }
    }
}
