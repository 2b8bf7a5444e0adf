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
    // Shaders/Neighbours/CountingSort.compute, BlockScan.hlsl and Emitters/Drains.hlsl on the CPU.
    static class CountingSort
    {
        public const int Threads = 128, CellsPerRun = 64;
        public const int ScanThreads = 256, ScanItemsPerThread = 32, ScanItems = ScanThreads * ScanItemsPerThread;
        public const uint NoTotals = 0xFFFFFFFFu, DrainedKey = 0xFFFFFFFFu;
        const int MaxDrains = 16, DrainSphere = 1;

        public static uint RunCount(in FluidConstants c) => (c.CellCount + CellsPerRun - 1) / CellsPerRun;

        public static bool InDrain(float3 x, NativeArray<DrainVolume> drainVolumes, uint drainCount)
        {
            bool inside = false;
            for (uint d = 0; d < MaxDrains; d++)
            {
                if (d < drainCount)
                {
                    DrainVolume v = drainVolumes[(int)d];
                    float3 r = x - Hlsl.xyz(v.Centre);
                    float3 e = Hlsl.xyz(v.Extent);
                    if ((uint)v.Centre.W == DrainSphere ? dot(r, r) <= v.Extent.X * v.Extent.X
                        : abs(r.x) <= e.x && abs(r.y) <= e.y && abs(r.z) <= e.z)
                        inside = true;
                }
            }
            return inside;
        }

        public static void CountCell(int i, in FluidConstants c, NativeArray<float4> positions, NativeArray<uint> sortKeys,
            NativeArray<uint> arrivalRanks, NativeArray<uint> cellCounts, NativeArray<uint> blockSums, bool drained)
        {
            if (drained)
            {
                sortKeys[i] = DrainedKey;
                return;
            }
            uint key = CellGrid.CellKey(c, CellGrid.CellOf(c, positions[i].xyz));
            uint arrival = Hlsl.InterlockedAdd(cellCounts, key, 1);
            Hlsl.InterlockedAdd(blockSums, key / CellsPerRun, 1);
            sortKeys[i] = key;
            arrivalRanks[i] = arrival;
        }

        public static uint LoadBlockSum(NativeArray<uint> blockSums, uint b, uint levelFirst, uint levelCount)
        {
            uint sum = 0;
            if (b < levelCount)
                sum = blockSums[(int)(levelFirst + b)];
            return sum;
        }

        /// <summary>GroupSum: the tree of BlockScan.hlsl, one phase per barrier.</summary>
        public static unsafe uint GroupSum(uint* scanTree)
        {
            for (uint stride = ScanThreads / 2; stride > 0; stride >>= 1)
                for (uint thread = 0; thread < stride; thread++)
                    scanTree[thread] += scanTree[thread + stride];
            return scanTree[0];
        }

        /// <summary>GroupExclusiveScan in place: Blelloch's up-sweep and down-sweep, one phase per barrier.</summary>
        public static unsafe void GroupExclusiveScan(uint* scanTree)
        {
            uint d;
            for (d = 1; d < ScanThreads; d <<= 1)
                for (uint thread = 0; thread < ScanThreads; thread++)
                {
                    uint right = (2 * thread + 2) * d - 1;
                    if (right < ScanThreads)
                        scanTree[right] += scanTree[right - d];
                }
            scanTree[ScanThreads - 1] = 0;
            for (d = ScanThreads / 2; d > 0; d >>= 1)
                for (uint thread = 0; thread < ScanThreads; thread++)
                {
                    uint right = (2 * thread + 2) * d - 1;
                    if (right < ScanThreads)
                    {
                        uint left = scanTree[right - d];
                        scanTree[right - d] = scanTree[right];
                        scanTree[right] += left;
                    }
                }
        }
    }

    [BurstCompile]
    struct CountCells : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> Positions;
        public NativeArray<uint> SortKeys, ArrivalRanks;
        [NativeDisableParallelForRestriction] public NativeArray<uint> CellCounts, BlockSums;

        public void Execute(int i)
        {
            if (i < LiveCount[0])
                CountingSort.CountCell(i, FluidConstants, Positions, SortKeys, ArrivalRanks, CellCounts, BlockSums, false);
        }
    }

    [BurstCompile]
    struct CountCellsDraining : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public DrainConstants DrainConstants;
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> Positions;
        [ReadOnly] public NativeArray<DrainVolume> DrainVolumes;
        public NativeArray<uint> SortKeys, ArrivalRanks;
        [NativeDisableParallelForRestriction] public NativeArray<uint> CellCounts, BlockSums;

        public void Execute(int i)
        {
            if (i < LiveCount[0])
            {
                bool drained = CountingSort.InDrain(Positions[i].xyz, DrainVolumes, DrainConstants.DrainCount);
                CountingSort.CountCell(i, FluidConstants, Positions, SortKeys, ArrivalRanks, CellCounts, BlockSums, drained);
            }
        }
    }

    [BurstCompile]
    struct SumBlockSums : IJobParallelFor
    {
        [NativeDisableParallelForRestriction] public NativeArray<uint> BlockSums;
        public uint ScanLevelFirst, ScanLevelCount, ScanLevelTotals;

        public unsafe void Execute(int group)
        {
            uint* scanTree = stackalloc uint[CountingSort.ScanThreads];
            for (uint thread = 0; thread < CountingSort.ScanThreads; thread++)
            {
                uint first = (uint)group * CountingSort.ScanItems + thread * CountingSort.ScanItemsPerThread;
                uint sum = 0;
                for (uint k = 0; k < CountingSort.ScanItemsPerThread; k++)
                    sum += CountingSort.LoadBlockSum(BlockSums, first + k, ScanLevelFirst, ScanLevelCount);
                scanTree[thread] = sum;
            }
            BlockSums[(int)(ScanLevelTotals + (uint)group)] = CountingSort.GroupSum(scanTree);
        }
    }

    [BurstCompile]
    struct ScanBlockSums : IJobParallelFor
    {
        [NativeDisableParallelForRestriction] public NativeArray<uint> BlockSums;
        public uint ScanLevelFirst, ScanLevelCount, ScanLevelTotals;

        public unsafe void Execute(int group)
        {
            uint* scanTree = stackalloc uint[CountingSort.ScanThreads];
            uint blockFirst = (uint)group * CountingSort.ScanItems;
            for (uint thread = 0; thread < CountingSort.ScanThreads; thread++)
            {
                uint first = blockFirst + thread * CountingSort.ScanItemsPerThread;
                uint sum = 0;
                for (uint k = 0; k < CountingSort.ScanItemsPerThread; k++)
                    sum += CountingSort.LoadBlockSum(BlockSums, first + k, ScanLevelFirst, ScanLevelCount);
                scanTree[thread] = sum;
            }
            CountingSort.GroupExclusiveScan(scanTree);
            // The level above is read before any entry of this block is written: it is another part of BlockSums.
            uint offset = ScanLevelTotals != CountingSort.NoTotals ? BlockSums[(int)(ScanLevelTotals + (uint)group)] : 0;
            for (uint thread = 0; thread < CountingSort.ScanThreads; thread++)
            {
                uint first = blockFirst + thread * CountingSort.ScanItemsPerThread;
                uint running = scanTree[thread] + offset;
                for (uint k = 0; k < CountingSort.ScanItemsPerThread; k++)
                {
                    uint item = CountingSort.LoadBlockSum(BlockSums, first + k, ScanLevelFirst, ScanLevelCount);
                    if (first + k < ScanLevelCount)
                        BlockSums[(int)(ScanLevelFirst + first + k)] = running;
                    running += item;
                }
            }
        }
    }

    [BurstCompile]
    struct WriteCellStarts : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [NativeDisableParallelForRestriction] public NativeArray<uint> BlockSums, CellStarts, CellCounts;

        public void Execute(int thread)
        {
            uint run = (uint)thread;
            if (run >= CountingSort.RunCount(FluidConstants)) return;

            uint first = run * CountingSort.CellsPerRun;
            uint last = min(first + CountingSort.CellsPerRun, FluidConstants.CellCount);
            uint running = BlockSums[(int)run];
            BlockSums[(int)run] = 0;
            for (uint c = first; c < last; c++)
            {
                CellStarts[(int)c] = running;
                running += CellCounts[(int)c];
                CellCounts[(int)c] = 0;
            }
            if (last == FluidConstants.CellCount)
                CellStarts[(int)FluidConstants.CellCount] = running;
        }
    }

    [BurstCompile]
    struct ListCellMembers : IJobParallelFor
    {
        [ReadOnly] public NativeArray<uint> LiveCount, SortKeys, ArrivalRanks, CellStarts;
        [NativeDisableParallelForRestriction] public NativeArray<uint> CellMembers;

        public void Execute(int i)
        {
            if (i >= LiveCount[0]) return;

            uint key = SortKeys[i];
            if (key == CountingSort.DrainedKey) return;
            CellMembers[(int)(CellStarts[(int)key] + ArrivalRanks[i])] = (uint)i;
        }
    }

    [BurstCompile]
    struct ScatterParticles : IJobParallelFor
    {
        [ReadOnly] public NativeArray<uint> LiveCount, SortKeys, CellStarts, CellMembers, Ids;
        [ReadOnly] public NativeArray<float4> Positions, Velocities;
        [NativeDisableParallelForRestriction] public NativeArray<float4> SortedPositions, SortedVelocities, Forces;
        [NativeDisableParallelForRestriction] public NativeArray<uint> SortedIds;

        public void Execute(int i)
        {
            if (i >= LiveCount[0]) return;

            uint key = SortKeys[i];
            if (key == CountingSort.DrainedKey) return;
            uint first = CellStarts[(int)key];
            uint last = CellStarts[(int)key + 1];
            uint rank = 0;
            for (uint s = first; s < last; s++)
                rank += CellMembers[(int)s] < (uint)i ? 1u : 0u;

            int slot = (int)(first + rank);
            SortedPositions[slot] = Positions[i];
            SortedVelocities[slot] = Velocities[i];
            SortedIds[slot] = Ids[i];
            Forces[slot] = 0;
        }
    }
}
