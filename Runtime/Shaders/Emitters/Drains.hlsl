#ifndef RILL_DRAINS_INCLUDED
#define RILL_DRAINS_INCLUDED

// The drain volumes of a scene (Rill.Sph.Core.DrainVolume, field for field). The sorts read them
// only in their draining kernels, which a scene without drains never dispatches.
struct DrainVolume
{
    float4 Centre;   // xyz; w: DRAIN_BOX or DRAIN_SPHERE
    float4 Extent;   // box: half the edges, xyz; sphere: the radius, x
};

#define DRAIN_BOX 0
#define DRAIN_SPHERE 1

StructuredBuffer<DrainVolume> DrainVolumes;

// Its own block, not a loose constant: the sorts' loose constants belong to other kernels, and a kernel
// that reads one loose constant needs all of its file's set. Mirrored by Rill.Sph.Core.DrainConstants.
cbuffer DrainConstants
{
    uint DrainCount;
    uint DrainPadding0;
    uint DrainPadding1;
    uint DrainPadding2;
};

#define MAX_DRAINS 16   // mirrored by Rill.Sph.Core.FluidScene.MaxDrains

// Unrolled to MAX_DRAINS: the GPU-assisted validation layer instruments a loop bounded by a
// constant-buffer value into SPIR-V that lavapipe refuses ("invalid back or cross-edge in the CFG").
bool InDrain(float3 x)
{
    bool inside = false;
    [unroll]
    for (uint d = 0; d < MAX_DRAINS; d++)
    {
        if (d < DrainCount)
        {
            DrainVolume v = DrainVolumes[d];
            float3 r = x - v.Centre.xyz;
            if ((uint)v.Centre.w == DRAIN_SPHERE ? dot(r, r) <= v.Extent.x * v.Extent.x : all(abs(r) <= v.Extent.xyz))
                inside = true;
        }
    }
    return inside;
}

// The sort key of a drained particle: past every cell, so the sorted particles end before it.
#define DRAINED_KEY 0xFFFFFFFFu

#endif
