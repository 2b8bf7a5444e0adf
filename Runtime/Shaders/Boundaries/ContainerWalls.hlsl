#ifndef RILL_CONTAINER_WALLS_INCLUDED
#define RILL_CONTAINER_WALLS_INCLUDED

#include "../Common/FluidConstants.hlsl"

// The container's six walls as boundaries that push without pulling: each wall is the
// half-space behind its plane, counted as fluid at rest, so its share of a particle's density
// is the cubic spline integrated over that half-space, a function of the distance alone
// (Documentation~/methods.md, "Boundaries"). Rill.Sph.Core.ContainerWalls is the double twin.

// What the boundaries add to one particle's sums: volume = sum_b V_b W_ib (the share of the
// kernel inside walls) and gradient = sum_b V_b grad W_ib (pointing into the walls).
struct BoundarySample
{
    float3 gradient;
    float volume;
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
// overlap of two walls twice and push particles out of every edge.
// outside: 1 - volume so far; outsideGradient: its gradient.
// contact, contactGradient: the contact layers so far, added on top of the union.
void AddWall(inout float outside, inout float3 outsideGradient, inout float contact, inout float3 contactGradient,
             float distance, float3 inwardNormal)
{
    distance = max(distance, 0.0);
    float u = 1 - distance / WallContactReach;
    if (u > 0)
    {
        contact += CONTACT_VOLUME * u * u * u;
        contactGradient -= (3 * CONTACT_VOLUME * u * u / WallContactReach) * inwardNormal;
    }

    float s = saturate((distance + WallOffset) * InvSmoothingRadius);
    if (s >= 1) return;
    float volume = WallVolume(s);
    float3 volumeGradient = -WallPlane(s) * InvSmoothingRadius * inwardNormal;
    outsideGradient = outsideGradient * (1 - volume) - outside * volumeGradient;
    outside *= 1 - volume;
}

// distance to a face: from the particle to its plane along the inward normal; a particle past
// the plane counts as on it. The integrals start WallOffset behind each face, where a lattice at
// rest spacing reads rho0 in its first layer.
BoundarySample SampleContainer(float3 x)
{
    float outside = 1, contact = 0;
    float3 outsideGradient = 0, contactGradient = 0;
    AddWall(outside, outsideGradient, contact, contactGradient, x.x - BoxMin.x, float3(1, 0, 0));
    AddWall(outside, outsideGradient, contact, contactGradient, BoxMax.x - x.x, float3(-1, 0, 0));
    AddWall(outside, outsideGradient, contact, contactGradient, x.y - BoxMin.y, float3(0, 1, 0));
    AddWall(outside, outsideGradient, contact, contactGradient, BoxMax.y - x.y, float3(0, -1, 0));
    AddWall(outside, outsideGradient, contact, contactGradient, x.z - BoxMin.z, float3(0, 0, 1));
    AddWall(outside, outsideGradient, contact, contactGradient, BoxMax.z - x.z, float3(0, 0, -1));

    BoundarySample b;
    b.volume = 1 - outside + contact;
    b.gradient = contactGradient - outsideGradient;
    return b;
}

#endif
