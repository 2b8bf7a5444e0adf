#ifndef RILL_CELL_GRID_INCLUDED
#define RILL_CELL_GRID_INCLUDED

#include "FluidConstants.hlsl"

// The container is cut into cells of CellWidth x h x h. Along y and z a pair closer than h
// is at most one cell apart; along x each row of cells is clipped to the kernel sphere (see
// NeighbourRows.hlsl). Clamping keeps this true for a particle that left the box: clamping
// never moves two points further apart.
int3 CellOf(float3 position)
{
    int3 cell = (int3)floor((position - BoxMin.xyz) / float3(CellWidth, CellSize, CellSize));
    return clamp(cell, int3(0, 0, 0), int3(GridSizeX, GridSizeY, GridSizeZ) - 1);
}

// The linear cell index of the bounded grid: distinct cells never share a key, and the
// cells of one x-row are consecutive keys.
uint CellKey(int3 cell)
{
    return (uint)cell.x + GridSizeX * ((uint)cell.y + GridSizeY * (uint)cell.z);
}

#endif
