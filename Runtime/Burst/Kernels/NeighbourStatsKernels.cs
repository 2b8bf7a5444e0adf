// The fields are the kernel's resources, set by name by BurstBinding when it is dispatched.
#pragma warning disable CS0649

using Rill.Sph.Core;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;
using static Unity.Mathematics.math;

namespace Rill.Sph.Kernels
{
    // Shaders/Neighbours/NeighbourStats.compute on the CPU: diagnostics of the neighbour search.
    static class NeighbourStats
    {
        public const int Threads = 128;

        // A 32-bit integer mix (the "lowbias32" constants of Chris Wellons' hash prospector), as the kernel's HashId.
        public static uint HashId(uint x)
        {
            x ^= x >> 16;
            x *= 0x7feb352du;
            x ^= x >> 15;
            x *= 0x846ca68bu;
            x ^= x >> 16;
            return x;
        }
    }

    [BurstCompile]
    struct CountNeighbours : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts, SortedIds;
        [ReadOnly] public NativeArray<float4> SortedPositions;
        public NativeArray<uint4> NeighbourCounts;

        public void Execute(int thread)
        {
            ref FluidConstants c = ref FluidConstants;
            uint i = (uint)thread;
            if (i >= LiveCount[0]) return;

            float3 xi = SortedPositions[thread].xyz;
            int3 cell = CellGrid.CellOf(c, xi);
            uint4 counts = new uint4(0, 0, 0, 0);
            for (int dz = -1; dz <= 1; dz++)
            for (int dy = -1; dy <= 1; dy++)
            {
                uint2 row = CellGrid.NeighbourRow(c, CellStarts, xi, cell, dy, dz);
                counts.y += row.y - row.x;
                for (uint j = row.x; j < row.y; j++)
                {
                    float3 d = xi - SortedPositions[(int)j].xyz;
                    if (j == i || dot(d, d) >= c.SmoothingRadius2) continue;
                    counts.x += 1;
                    counts.z += SortedIds[(int)j];
                    counts.w += NeighbourStats.HashId(SortedIds[(int)j]);
                }
            }
            NeighbourCounts[thread] = counts;
        }
    }

    [BurstCompile]
    struct CountListedNeighbours : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public uint NeighbourListWords;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts, NeighbourList, SortedIds;
        [ReadOnly] public NativeArray<float4> SortedPositions;
        public NativeArray<uint4> NeighbourCounts;

        struct Listed : INeighbourBody
        {
            public NativeArray<uint> SortedIds;
            public uint4 Counts;

            public void Visit(uint j)
            {
                Counts.x += 1;
                Counts.z += SortedIds[(int)j];
                Counts.w += NeighbourStats.HashId(SortedIds[(int)j]);
            }
        }

        public void Execute(int thread)
        {
            uint i = (uint)thread, particles = LiveCount[0];
            if (i >= particles) return;

            var search = new NeighbourSearch { C = FluidConstants, CellStarts = CellStarts, NeighbourList = NeighbourList, SortedPositions = SortedPositions, NeighbourListWords = NeighbourListWords, ParticleCount = particles };
            var body = new Listed { SortedIds = SortedIds };
            search.ForEach(i, SortedPositions[thread].xyz, ref body);
            body.Counts.y = body.Counts.x;
            NeighbourCounts[thread] = body.Counts;
        }
    }
}
