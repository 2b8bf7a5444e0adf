using Rill.Sph.Core;
using Unity.Collections;
using Unity.Mathematics;
using static Unity.Mathematics.math;

namespace Rill.Sph.Kernels
{
    /// <summary>What a neighbour pass does for each neighbour j of slot i: FOR_EACH_NEIGHBOUR's BODY.</summary>
    interface INeighbourBody
    {
        void Visit(uint j);
    }

    /// <summary>What LIST_NEIGHBOURS runs for every candidate j, d = x_i - x_j: its CANDIDATE.</summary>
    interface ICandidate
    {
        void Visit(uint j, float3 d);
    }

    struct NoCandidate : ICandidate
    {
        public void Visit(uint j, float3 d) { }
    }

    /// <summary>
    /// Shaders/Common/NeighbourList.hlsl: the one neighbour loop of every CPU port, over the list where the slot has
    /// one, over the rows where it overflowed or the list is off, in the rows' order either way.
    /// </summary>
    struct NeighbourSearch
    {
        const int ListRows = 9, ListMaskWord = 0, ListCellWord = 9, ListStateWord = 10, ListBackstepBits = 3, ListMaskBits = 32;
        const uint ListMaxBackstep = 7u, ListOverflow = 0x80000000u;

        public FluidConstants C;
        public NativeArray<uint> CellStarts;
        public NativeArray<uint> NeighbourList;
        public NativeArray<float4> SortedPositions;
        public uint NeighbourListWords;
        public uint ParticleCount;

        uint ListWord(uint w, uint i) => NeighbourList[(int)(w * ParticleCount + i)];

        uint ListedRowKey(uint cellKey, uint r, uint state)
        {
            int dy = (int)(r % 3) - 1;
            int dz = (int)(r / 3) - 1;
            int back = (int)((state >> (ListBackstepBits * (int)r)) & ListMaxBackstep);
            return (uint)((int)cellKey + (int)C.GridSizeX * (dy + (int)C.GridSizeY * dz) - back);
        }

        public void ForEach<T>(uint i, float3 xi, ref T body) where T : struct, INeighbourBody
        {
            bool listed = NeighbourListWords > 0;
            uint state = 0;
            if (listed)
            {
                state = ListWord(ListStateWord, i);
                listed = (state & ListOverflow) == 0;
            }
            if (listed)
            {
                uint cellKey = ListWord(ListCellWord, i);
                for (uint r = 0; r < ListRows; r++)
                {
                    uint mask = ListWord(ListMaskWord + r, i);
                    if (mask != 0)
                    {
                        uint first = CellStarts[(int)ListedRowKey(cellKey, r, state)];
                        while (mask != 0)
                        {
                            uint j = first + Hlsl.FirstBitLow(mask);
                            mask &= mask - 1;
                            body.Visit(j);
                        }
                    }
                }
            }
            else
            {
                int3 cell = CellGrid.CellOf(C, xi);
                for (int dz = -1; dz <= 1; dz++)
                for (int dy = -1; dy <= 1; dy++)
                {
                    uint2 row = CellGrid.NeighbourRow(C, CellStarts, xi, cell, dy, dz);
                    for (uint j = row.x; j < row.y; j++)
                    {
                        float3 d = xi - SortedPositions[(int)j].xyz;
                        if (j != i && dot(d, d) < C.SmoothingRadius2)
                            body.Visit(j);
                    }
                }
            }
        }

        /// <summary>LIST_NEIGHBOURS: walks the rows for slot i and writes its words of the list (when it is on).</summary>
        public void List<T>(uint i, float3 xi, ref T candidate) where T : struct, ICandidate
        {
            int3 cell = CellGrid.CellOf(C, xi);
            bool fits = true;
            uint rowIndex = 0;
            uint state = 0;
            for (int dz = -1; dz <= 1; dz++)
            for (int dy = -1; dy <= 1; dy++)
            {
                int2 cells = CellGrid.RowCells(C, xi, cell, dy, dz);
                uint2 row = CellGrid.RowSlots(C, CellStarts, cells, cell.y + dy, cell.z + dz);
                uint mask = 0;
                bool beyond = false;
                for (uint j = row.x; j < row.y; j++)
                {
                    float3 d = xi - SortedPositions[(int)j].xyz;
                    candidate.Visit(j, d);
                    bool near = j != i && dot(d, d) < C.SmoothingRadius2;
                    uint k = j - row.x;
                    beyond = beyond || (near && k >= ListMaskBits);
                    mask |= (near && k < ListMaskBits ? 1u : 0u) << (int)(k & (ListMaskBits - 1));
                }
                uint back = mask != 0 ? (uint)(cell.x - cells.x) : 0u;
                fits = fits && !beyond && back <= ListMaxBackstep;
                state |= (back & ListMaxBackstep) << (ListBackstepBits * (int)rowIndex);
                WriteListWord(ListMaskWord + rowIndex, i, mask);
                rowIndex++;
            }
            WriteListWord(ListCellWord, i, CellGrid.CellKey(C, cell));
            WriteListWord(ListStateWord, i, state | (fits ? 0u : ListOverflow));
        }

        void WriteListWord(uint w, uint i, uint value)
        {
            if (NeighbourListWords > 0)
                NeighbourList[(int)(w * ParticleCount + i)] = value;
        }
    }
}
