using System;
using Unity.Jobs;

namespace Rill.Sph
{
    /// <summary>
    /// One kernel's CPU port: a job whose fields carry the names of the kernel's buffers, constant buffers (by
    /// type name) and loose constants. A kernel without group-shared memory runs one Execute per thread
    /// (SV_DispatchThreadID.x); one with it runs one Execute per group, each barrier of the HLSL splitting the
    /// group's threads into phases that run one after the other.
    /// </summary>
    sealed class BurstKernel
    {
        // Threads per batch of a parallel-for: enough work per batch that the scheduling costs little.
        const int ThreadsPerBatch = 64;

        readonly Func<object, int, JobHandle, JobHandle> schedule;

        BurstKernel(string name, int threadGroupSizeX, bool perGroup, Type job, Func<object, int, JobHandle, JobHandle> schedule)
        {
            Name = name;
            ThreadGroupSizeX = threadGroupSizeX;
            PerGroup = perGroup;
            Job = job;
            this.schedule = schedule;
        }

        public string Name { get; }
        public int ThreadGroupSizeX { get; }
        public bool PerGroup { get; }
        public Type Job { get; }

        // setup fills what a kernel's entry point fixes where twin kernels share one job (which solve, which term),
        // as ComputeDivergenceResidual and ComputeDensityResidual call one function in Dfsph.compute.

        /// <summary>A kernel run per thread: numthreads(threads, 1, 1).</summary>
        public static BurstKernel PerThread<T>(string name, int threads, Func<T, T> setup = null) where T : struct, IJobParallelFor
            => new BurstKernel(name, threads, false, typeof(T), (job, n, after) => Prepared((T)job, setup).Schedule(n, ThreadsPerBatch, after));

        /// <summary>A kernel with group-shared memory, run per group of numthreads(threads, 1, 1).</summary>
        public static BurstKernel PerGroupOf<T>(string name, int threads, Func<T, T> setup = null) where T : struct, IJobParallelFor
            => new BurstKernel(name, threads, true, typeof(T), (job, n, after) => Prepared((T)job, setup).Schedule(n, 1, after));

        static T Prepared<T>(T job, Func<T, T> setup) => setup == null ? job : setup(job);

        public JobHandle Schedule(object job, int groups, JobHandle after)
            => schedule(job, PerGroup ? groups : groups * ThreadGroupSizeX, after);
    }
}
