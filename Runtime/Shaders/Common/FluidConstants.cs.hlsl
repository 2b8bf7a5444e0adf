#ifndef RILL_FLUID_CONSTANTS_CS_INCLUDED
#define RILL_FLUID_CONSTANTS_CS_INCLUDED

// Generated from Rill.Sph.Core.FluidConstants.Declaration by KernelConstantsTests (RILL_REGENERATE=1 rewrites it); edit the declaration, not this file.
cbuffer FluidConstants
{
    float4 BoxMin;                  // container corner, xyz
    float4 BoxMax;                  // opposite corner, xyz
    float4 Gravity;                 // acceleration, xyz

    uint   Capacity;                // slots of every per-particle buffer
    uint   SortCount;               // Capacity rounded up to a power of two: the bitonic sort's length
    uint   CellCount;               // GridSize.x * GridSize.y * GridSize.z
    float  CellSize;                // cell side along y and z, = SmoothingRadius

    uint   GridSizeX;
    uint   GridSizeY;
    uint   GridSizeZ;
    float  TimeStep;

    float  SmoothingRadius;         // h
    float  SmoothingRadius2;        // h^2
    float  ParticleMass;            // m = rho0 * spacing^3
    float  RestDensity;             // rho0

    float  Stiffness;               // k in p = k (rho - rho0)
    float  Viscosity;               // mu
    float  Restitution;             // share of normal speed kept after a wall hit
    float  MinDistance;             // below this a pair has no defined direction

    float  Poly6Scale;              // 315 / (64 pi h^9)
    float  SpikyGradientScale;      // -45 / (pi h^6)
    float  ViscosityLaplacianScale; // 45 / (pi h^6)
    float  CellWidth;               // cell side along x, CellSize / CellGrid.RowSubdivisions

    float  CourantNumber;           // lambda of the adaptive time step
    float  SoundSpeed;              // the method's speed of sound: sqrt(k), Wcsph's c, 0 for Dfsph
    float  ViscousTimeLimit;        // 0.125 h^2 rho0 / mu (a large number when mu = 0)
    uint   AdaptiveStep;            // 1: TimeStep.compute chooses dt; 0: dt = TimeStep

    float  SplineScale;             // 8 / (pi h^3), the cubic spline's W(0)
    float  SplineGradientScale;     // 48 / (pi h^3)
    float  InvSmoothingRadius;      // 1 / h
    float  ParticleVolume;          // V = spacing^3 / the kernel sum of a cubic lattice at this h (CubicLattice.KernelSum): Dfsph's

    float  KinematicViscosity;      // nu = mu / rho0
    float  WallOffset;              // how far the walls' kernel integrals sit behind the faces (ContainerWalls.WallOffset)
    float  WallContactReach;        // how far from a face the walls' contact layer reaches (ContainerWalls.ContactReach)
    uint   ColliderCount;           // colliders in the Colliders buffer (Boundaries/Colliders.hlsl)

    float  ParticleSpacing;         // s
    float  CourantLength;           // the length in the CFL limits: h, or 2 s for Dfsph (FluidSettings.CourantLength)
    float  ContactMargin;           // the least distance the velocity-level contact leaves to a face (FluidConstants.ContactMarginShare)
    uint   WallStepLimit;           // 1: the clock limits how fast a particle closes on a face (TimeStep.compute; Dfsph)
};

#endif
