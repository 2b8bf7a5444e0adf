// The fields are the kernel's resources, set by name by BurstBinding when it is dispatched.
#pragma warning disable CS0649

using Rill.Sph.Core;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace Rill.Sph.Kernels
{
    // Shaders/Neighbours/NeighbourList.compute on the CPU: a slot's words lie ParticleCount apart, so the
    // list is written outside the parallel-for's own indices.
    [BurstCompile]
    struct ListNeighbours : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public uint NeighbourListWords;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts;
        [ReadOnly] public NativeArray<float4> SortedPositions;
        [NativeDisableParallelForRestriction] public NativeArray<uint> NeighbourList;

        public void Execute(int thread)
        {
            uint i = (uint)thread;
            uint particles = LiveCount[0];
            if (i >= particles) return;

            var search = new NeighbourSearch { C = FluidConstants, CellStarts = CellStarts, NeighbourList = NeighbourList, SortedPositions = SortedPositions, NeighbourListWords = NeighbourListWords, ParticleCount = particles };
            var none = new NoCandidate();
            search.List(i, SortedPositions[thread].xyz, ref none);
        }
    }
}
