#ifndef RILL_CONTAINER_WALLS_INCLUDED
#define RILL_CONTAINER_WALLS_INCLUDED

#include "../Common/FluidConstants.hlsl"

// The container's six walls as boundaries that push without pulling: each wall is the
// half-space behind its plane, counted as fluid at rest, so its share of a particle's density
// is the cubic spline integrated over that half-space, a function of the distance alone
// (Documentation~/methods.md, "Boundaries"). Rill.Sph.Core.ContainerWalls is the double twin.

// What the boundaries add to one particle's sums: volume = sum_b V_b W_ib (the share of the
// kernel inside walls), gradient = sum_b V_b grad W_ib (pointing into the walls) and
// flux = sum_b v_b . V_b grad W_ib, the part of (v_i - v_b) . G_b that moving walls bring.
struct BoundarySample
{
    float3 gradient;
    float volume;
    float flux;
};

// Gamma(s), s = d / h: the kernel's integral over the half-space at distance d.
float WallVolume(float s)
{
    if (s <= 0.5)
        return 0.5 + s * (-1.4 + s * s * (8.0 / 3.0 + s * s * (-4.8 + 3.2 * s)));
    float t = 1 - s;
    return (8.0 / 15.0) * t * t * t * t * t * (1 + 2 * s);
}

// A(s): the kernel's integral over the plane at distance d, times h; dGamma/dd = -A / h.
float WallPlane(float s)
{
    if (s <= 0.5)
        return 1.4 + s * s * (-8 + s * s * (24 - 19.2 * s));
    float t = 1 - s;
    return 1.6 * t * t * t * t * (1 + 4 * s);
}

// The contact layer's share at a face (ContainerWalls.ContactVolume): within WallContactReach of
// a face the wall's share grows by CONTACT_VOLUME (1 - d / reach)^3. The integrals alone make a
// particle's density by a wall independent of its distance to it, so nothing in the density
// constraint would hold the first layer off the face against the pressure of the fluid behind it.
#define CONTACT_VOLUME 0.5

// The union of the walls' half-spaces: the share of the kernel outside the fluid is
// 1 - prod_f (1 - Gamma_f), exact for one wall, at the line where two walls meet (1/4) and at a
// corner (1/8), and what a separable kernel gives everywhere. A plain sum would count the
// overlap of two walls twice and push particles out of every edge. The contact layers add on
// top of the union. Each term carries its wall's velocity into the flux by the same product rule.
struct BoundarySum
{
    float outside;              // 1 - the union's volume so far
    float3 outsideGradient;
    float outsideFlux;          // sum_f v_f . (the part of outsideGradient that wall f brought)
    float contact;
    float3 contactGradient;
    float contactFlux;
};

BoundarySum EmptyBoundarySum()
{
    BoundarySum b;
    b.outside = 1;
    b.outsideGradient = 0;
    b.outsideFlux = 0;
    b.contact = 0;
    b.contactGradient = 0;
    b.contactFlux = 0;
    return b;
}

// distance: from the particle to the wall's plane along inwardNormal, which points into the fluid;
// a particle past the plane counts as on it.
void AddWall(inout BoundarySum b, float distance, float3 inwardNormal, float3 wallVelocity)
{
    distance = max(distance, 0.0);
    float u = 1 - distance / WallContactReach;
    if (u > 0)
    {
        float3 contactGradient = -(3 * CONTACT_VOLUME * u * u / WallContactReach) * inwardNormal;
        b.contact += CONTACT_VOLUME * u * u * u;
        b.contactGradient += contactGradient;
        b.contactFlux += dot(wallVelocity, contactGradient);
    }

    float s = saturate((distance + WallOffset) * InvSmoothingRadius);
    if (s >= 1) return;
    float volume = WallVolume(s);
    float3 volumeGradient = -WallPlane(s) * InvSmoothingRadius * inwardNormal;
    b.outsideGradient = b.outsideGradient * (1 - volume) - b.outside * volumeGradient;
    b.outsideFlux = b.outsideFlux * (1 - volume) - b.outside * dot(wallVelocity, volumeGradient);
    b.outside *= 1 - volume;
}

// The integrals start WallOffset behind each face, where a lattice at rest spacing reads rho0 in
// its first layer. The container stands still.
void AddContainer(inout BoundarySum b, float3 x)
{
    AddWall(b, x.x - BoxMin.x, float3(1, 0, 0), 0);
    AddWall(b, BoxMax.x - x.x, float3(-1, 0, 0), 0);
    AddWall(b, x.y - BoxMin.y, float3(0, 1, 0), 0);
    AddWall(b, BoxMax.y - x.y, float3(0, -1, 0), 0);
    AddWall(b, x.z - BoxMin.z, float3(0, 0, 1), 0);
    AddWall(b, BoxMax.z - x.z, float3(0, 0, -1), 0);
}

BoundarySample FinishBoundarySum(BoundarySum b)
{
    BoundarySample sample;
    sample.volume = 1 - b.outside + b.contact;
    sample.gradient = b.contactGradient - b.outsideGradient;
    sample.flux = b.contactFlux - b.outsideFlux;
    return sample;
}

#endif
