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

        readonly Func<BurstBinding> bind;

        BurstKernel(string name, int threadGroupSizeX, bool perGroup, Func<BurstBinding> bind)
        {
            Name = name;
            ThreadGroupSizeX = threadGroupSizeX;
            PerGroup = perGroup;
            this.bind = bind;
        }

        public string Name { get; }
        public int ThreadGroupSizeX { get; }
        public bool PerGroup { get; }

        // setup fills what a kernel's entry point fixes where twin kernels share one job (which solve, which term),
        // as ComputeDivergenceResidual and ComputeDensityResidual call one function in Dfsph.compute.

        /// <summary>A kernel run per thread: numthreads(threads, 1, 1).</summary>
        public static BurstKernel PerThread<T>(string name, int threads, Func<T, T> setup = null) where T : struct, IJobParallelFor
            => new BurstKernel(name, threads, false, () => new BurstBinding<T>(setup, ThreadsPerBatch));

        /// <summary>A kernel with group-shared memory, run per group of numthreads(threads, 1, 1).</summary>
        public static BurstKernel PerGroupOf<T>(string name, int threads, Func<T, T> setup = null) where T : struct, IJobParallelFor
            => new BurstKernel(name, threads, true, () => new BurstBinding<T>(setup, 1));

        /// <summary>The kernel's job for one shader to bind.</summary>
        public BurstBinding Bind() => bind();

        /// <summary>The Execute calls of a dispatch of groups thread groups.</summary>
        public int Executions(int groups) => PerGroup ? groups : checked(groups * ThreadGroupSizeX);
    }
}
