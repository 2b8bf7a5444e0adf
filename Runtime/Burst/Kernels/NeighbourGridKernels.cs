// The fields are the kernel's resources, set by name by BurstBinding when it is dispatched.
#pragma warning disable CS0649

using Rill.Sph.Core;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace Rill.Sph.Kernels
{
    // Shaders/Neighbours/NeighbourGrid.compute on the CPU: the bitonic sort's grid.
    static class NeighbourGrid
    {
        public const int Threads = 128;

        public static void ComputeCellKey(int i, in FluidConstants c, uint particles, NativeArray<float4> positions, bool draining,
            NativeArray<DrainVolume> drainVolumes, uint drainCount, NativeArray<uint> sortKeys, NativeArray<uint> sortIndices)
        {
            uint key = CountingSort.DrainedKey;
            if (i < particles)
            {
                float3 x = positions[i].xyz;
                bool drained = false;
                if (draining)
                    drained = CountingSort.InDrain(x, drainVolumes, drainCount);
                if (!drained)
                    key = CellGrid.CellKey(c, CellGrid.CellOf(c, x));
            }
            sortKeys[i] = key;
            sortIndices[i] = (uint)i;
        }

        // Ties on the key are broken by the index: the order is total, the same on every device.
        public static bool Precedes(uint keyA, uint indexA, uint keyB, uint indexB) => keyA < keyB || (keyA == keyB && indexA < indexB);
    }

    [BurstCompile]
    struct ComputeCellKeys : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> Positions;
        public NativeArray<uint> SortKeys, SortIndices;

        public void Execute(int i)
        {
            if (i < FluidConstants.SortCount)
                NeighbourGrid.ComputeCellKey(i, FluidConstants, LiveCount[0], Positions, false, default, 0, SortKeys, SortIndices);
        }
    }

    [BurstCompile]
    struct ComputeCellKeysDraining : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public DrainConstants DrainConstants;
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> Positions;
        [ReadOnly] public NativeArray<DrainVolume> DrainVolumes;
        public NativeArray<uint> SortKeys, SortIndices;

        public void Execute(int i)
        {
            if (i < FluidConstants.SortCount)
                NeighbourGrid.ComputeCellKey(i, FluidConstants, LiveCount[0], Positions, true, DrainVolumes, DrainConstants.DrainCount, SortKeys, SortIndices);
        }
    }

    /// <summary>One compare-exchange pass of Batcher's bitonic merge: each pair is one thread's, two slots apart.</summary>
    [BurstCompile]
    struct SortPairs : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public uint SortBlock, SortStride;
        [NativeDisableParallelForRestriction] public NativeArray<uint> SortKeys, SortIndices;

        public void Execute(int thread)
        {
            uint pair = (uint)thread;
            if (pair >= FluidConstants.SortCount / 2) return;

            int low = (int)(2 * SortStride * (pair / SortStride) + pair % SortStride);
            int high = low + (int)SortStride;
            bool ascending = (low & SortBlock) == 0;

            uint keyLow = SortKeys[low], keyHigh = SortKeys[high];
            uint indexLow = SortIndices[low], indexHigh = SortIndices[high];
            if (NeighbourGrid.Precedes(keyHigh, indexHigh, keyLow, indexLow) == ascending)
            {
                SortKeys[low] = keyHigh;
                SortKeys[high] = keyLow;
                SortIndices[low] = indexHigh;
                SortIndices[high] = indexLow;
            }
        }
    }

    /// <summary>CellStarts[c] = the first sorted slot with key >= c, by binary search.</summary>
    [BurstCompile]
    struct FindCellStarts : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<uint> LiveCount, SortKeys;
        public NativeArray<uint> CellStarts;

        public void Execute(int thread)
        {
            uint cell = (uint)thread;
            if (cell > FluidConstants.CellCount) return;

            uint first = 0;
            uint count = LiveCount[0];
            while (count > 0)
            {
                uint halfCount = count / 2;
                if (SortKeys[(int)(first + halfCount)] < cell)
                {
                    first += halfCount + 1;
                    count -= halfCount + 1;
                }
                else
                {
                    count = halfCount;
                }
            }
            CellStarts[thread] = first;
        }
    }

    [BurstCompile]
    struct ReorderParticles : IJobParallelFor
    {
        [ReadOnly] public NativeArray<uint> LiveCount, SortIndices, Ids;
        [ReadOnly] public NativeArray<float4> Positions, Velocities;
        public NativeArray<float4> SortedPositions, SortedVelocities, Forces;
        public NativeArray<uint> SortedIds;

        public void Execute(int i)
        {
            if (i >= LiveCount[0]) return;

            int source = (int)SortIndices[i];
            SortedPositions[i] = Positions[source];
            SortedVelocities[i] = Velocities[source];
            SortedIds[i] = Ids[source];
            Forces[i] = 0;
        }
    }
}
