// Generated from Rill.Sph.Core.FluidConstants.Declaration by KernelConstantsTests (RILL_REGENERATE=1 rewrites it); edit the declaration, not this file.
using System.Numerics;
using System.Runtime.InteropServices;

namespace Rill.Sph.Core
{
    /// <summary>The cbuffer FluidConstants of Shaders/Common/FluidConstants.cs.hlsl, field for field.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public partial struct FluidConstants
    {
        /// <summary>container corner, xyz</summary>
        public Vector4 BoxMin;
        /// <summary>opposite corner, xyz</summary>
        public Vector4 BoxMax;
        /// <summary>acceleration, xyz</summary>
        public Vector4 Gravity;

        /// <summary>slots of every per-particle buffer</summary>
        public uint Capacity;
        /// <summary>Capacity rounded up to a power of two: the bitonic sort's length</summary>
        public uint SortCount;
        /// <summary>GridSize.x * GridSize.y * GridSize.z</summary>
        public uint CellCount;
        /// <summary>cell side along y and z, = SmoothingRadius</summary>
        public float CellSize;

        public uint GridSizeX;
        public uint GridSizeY;
        public uint GridSizeZ;
        public float TimeStep;

        /// <summary>h</summary>
        public float SmoothingRadius;
        /// <summary>h^2</summary>
        public float SmoothingRadius2;
        /// <summary>m = rho0 * spacing^3</summary>
        public float ParticleMass;
        /// <summary>rho0</summary>
        public float RestDensity;

        /// <summary>k in p = k (rho - rho0)</summary>
        public float Stiffness;
        /// <summary>mu</summary>
        public float Viscosity;
        /// <summary>share of normal speed kept after a wall hit</summary>
        public float Restitution;
        /// <summary>below this a pair has no defined direction</summary>
        public float MinDistance;

        /// <summary>315 / (64 pi h^9)</summary>
        public float Poly6Scale;
        /// <summary>-45 / (pi h^6)</summary>
        public float SpikyGradientScale;
        /// <summary>45 / (pi h^6)</summary>
        public float ViscosityLaplacianScale;
        /// <summary>cell side along x, CellSize / CellGrid.RowSubdivisions</summary>
        public float CellWidth;

        /// <summary>lambda of the adaptive time step</summary>
        public float CourantNumber;
        /// <summary>the method's speed of sound: sqrt(k), Wcsph's c, 0 for Dfsph</summary>
        public float SoundSpeed;
        /// <summary>0.125 h^2 rho0 / mu (a large number when mu = 0)</summary>
        public float ViscousTimeLimit;
        /// <summary>1: TimeStep.compute chooses dt; 0: dt = TimeStep</summary>
        public uint AdaptiveStep;

        /// <summary>8 / (pi h^3), the cubic spline's W(0)</summary>
        public float SplineScale;
        /// <summary>48 / (pi h^3)</summary>
        public float SplineGradientScale;
        /// <summary>1 / h</summary>
        public float InvSmoothingRadius;
        /// <summary>V = spacing^3 / the kernel sum of a cubic lattice at this h (CubicLattice.KernelSum): Dfsph's</summary>
        public float ParticleVolume;

        /// <summary>nu = mu / rho0</summary>
        public float KinematicViscosity;
        /// <summary>how far the walls' kernel integrals sit behind the faces (ContainerWalls.WallOffset)</summary>
        public float WallOffset;
        /// <summary>how far from a face the walls' contact layer reaches (ContainerWalls.ContactReach)</summary>
        public float WallContactReach;
        /// <summary>colliders in the Colliders buffer (Boundaries/Colliders.hlsl)</summary>
        public uint ColliderCount;

        /// <summary>s</summary>
        public float ParticleSpacing;
        /// <summary>the length in the CFL limits: h, or 2 s for Dfsph (FluidSettings.CourantLength)</summary>
        public float CourantLength;
        /// <summary>the least distance the velocity-level contact leaves to a face (FluidConstants.ContactMarginShare)</summary>
        public float ContactMargin;
        /// <summary>1: the clock limits how fast a particle closes on a face (TimeStep.compute; Dfsph)</summary>
        public uint WallStepLimit;
    }
}
