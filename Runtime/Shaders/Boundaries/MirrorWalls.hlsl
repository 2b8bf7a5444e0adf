#ifndef RILL_MIRROR_WALLS_INCLUDED
#define RILL_MIRROR_WALLS_INCLUDED

#include "../Common/FluidConstants.hlsl"

// The container's faces as mirrors (Dfsph): behind each face the fluid continues as its own mirror
// image, each image carrying its particle's pressure and its velocity with the normal part reversed
// (free slip; ghost particles of Colagrossi & Landrini 2003, J. Comput. Phys. 191, 448-475, sec. 3).
// Near an edge or a corner the images are every composition of the near faces' reflections, exact
// for a box: the fluid there continues as it would in the box's mirrored copies. A particle's
// density then reads what it would read with the fluid on both sides, so a lattice at s/2 from a
// face reads rho0 at every h, and it rises as a particle closes on the face (it meets its own image
// and its neighbours' images): the wall restores. An image lies no nearer to x_i than its particle,
// so every image within h belongs to a neighbour within h: the neighbour list is all it needs
// (Documentation~/methods.md, "Boundaries"). Rill.Sph.Core.MirrorWalls is the double twin.

// Which faces mirror for a particle: on each axis the nearer face, if within h.
struct Mirrors
{
    float3 twiceFace;   // twice the nearer face's coordinate on each axis
    uint mask;          // bit a: that face is within h, so its images count
};

// The nearer of the two faces on one axis; a particle past a face mirrors about itself, so that no
// face ever lies beyond it and its own image never pushes it further out.
float NearerFace(float x, float lo, float hi, uint bit, inout uint mask)
{
    float face = x - lo <= hi - x ? min(lo, x) : max(hi, x);
    if (abs(x - face) < SmoothingRadius) mask |= bit;
    return 2 * face;
}

Mirrors MirrorsAt(float3 x)
{
    Mirrors m;
    m.mask = 0;
    m.twiceFace.x = NearerFace(x.x, BoxMin.x, BoxMax.x, 1u, m.mask);
    m.twiceFace.y = NearerFace(x.y, BoxMin.y, BoxMax.y, 2u, m.mask);
    m.twiceFace.z = NearerFace(x.z, BoxMin.z, BoxMax.z, 4u, m.mask);
    return m;
}

// The axes a subset of the faces (1..7, bit a for axis a) reflects.
float3 Reflected(uint subset) { return float3(subset & 1u, (subset >> 1) & 1u, (subset >> 2) & 1u); }

// x reflected in the faces of the subset.
float3 Image(float3 x, uint subset, Mirrors m)
{
    float3 k = Reflected(subset);
    return x + k * (m.twiceFace - 2 * x);
}

// The image's velocity: its normal parts reversed, the container standing still.
float3 ImageVelocity(float3 v, uint subset) { return v * (1 - 2 * Reflected(subset)); }

// The subsets of the faces near x_i are the non-empty subsets of m.mask, each an image: a loop takes them
// from m.mask down, for (subset = m.mask; subset != 0; subset = NextSubset(subset, m)), and visits none far
// from every face. (Testing each of the seven subsets for every neighbour cost a quarter of the density
// solve's time in scene S, performance.md.)
uint NextSubset(uint subset, Mirrors m) { return (subset - 1) & m.mask; }

#endif
