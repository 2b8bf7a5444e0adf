using Rill.Sph.Core;
using Unity.Collections;
using Unity.Mathematics;
using static Unity.Mathematics.math;

namespace Rill.Sph.Kernels
{
    // Shaders/Common/CellGrid.hlsl and NeighbourRows.hlsl.
    static class CellGrid
    {
        public static int3 CellOf(in FluidConstants c, float3 position)
        {
            int3 cell = (int3)floor((position - Hlsl.xyz(c.BoxMin)) / float3(c.CellWidth, c.CellSize, c.CellSize));
            return clamp(cell, int3(0, 0, 0), int3((int)c.GridSizeX, (int)c.GridSizeY, (int)c.GridSizeZ) - 1);
        }

        public static uint CellKey(in FluidConstants c, int3 cell)
            => (uint)cell.x + c.GridSizeX * ((uint)cell.y + c.GridSizeY * (uint)cell.z);

        static float SlabGap(in FluidConstants c, float x, float lo) => max(max(lo - x, x - (lo + c.CellSize)), 0.0f);

        public static int2 RowCells(in FluidConstants c, float3 x, int3 cell, int dy, int dz)
        {
            int y = cell.y + dy;
            int z = cell.z + dz;
            if (y < 0 || y >= (int)c.GridSizeY || z < 0 || z >= (int)c.GridSizeZ)
                return int2(0, -1);

            float gapY = SlabGap(c, x.y, c.BoxMin.Y + y * c.CellSize);
            float gapZ = SlabGap(c, x.z, c.BoxMin.Z + z * c.CellSize);
            float reach2 = c.SmoothingRadius2 - gapY * gapY - gapZ * gapZ;
            if (reach2 < 0)
                return int2(0, -1);

            float reach = sqrt(reach2) + 1e-4f * c.CellWidth;
            int last = (int)c.GridSizeX - 1;
            int first = clamp((int)floor((x.x - reach - c.BoxMin.X) / c.CellWidth), 0, last);
            int final = clamp((int)floor((x.x + reach - c.BoxMin.X) / c.CellWidth), 0, last);
            return int2(first, final);
        }

        public static uint2 RowSlots(in FluidConstants c, NativeArray<uint> cellStarts, int2 cells, int y, int z)
        {
            if (cells.y < cells.x)
                return new uint2(0, 0);
            return new uint2(cellStarts[(int)CellKey(c, int3(cells.x, y, z))], cellStarts[(int)CellKey(c, int3(cells.y, y, z)) + 1]);
        }

        public static uint2 NeighbourRow(in FluidConstants c, NativeArray<uint> cellStarts, float3 x, int3 cell, int dy, int dz)
            => RowSlots(c, cellStarts, RowCells(c, x, cell, dy, dz), cell.y + dy, cell.z + dz);
    }
}
