using System;
using System.Numerics;
using Constant = Rill.Sph.Core.KernelConstants<Rill.Sph.Core.FluidConstants.Inputs>.Field;

namespace Rill.Sph.Core
{
    /// <summary>The constants every kernel reads: their declaration, from which FluidConstants.g.cs is generated.</summary>
    public partial struct FluidConstants
    {
        /// <summary>
        /// How near a face the velocity-level contact lets a particle come within a step, as a share of the spacing
        /// (Integrate.compute, Advect): a margin against rounding, so that no particle reaches the clamp.
        /// </summary>
        public const float ContactMarginShare = 0.01f;

        /// <summary>What the constants are computed from: the settings and the scene's container, grid and buffers.</summary>
        public readonly struct Inputs
        {
            public readonly FluidSettings Settings;
            public readonly Box Container;
            public readonly CellGrid Grid;
            public readonly int Capacity, ColliderCount;
            public readonly SmoothingKernels Kernels;
            public readonly CubicSpline Spline;

            public Inputs(FluidSettings settings, Box container, CellGrid grid, int capacity, int colliderCount)
            {
                Settings = settings;
                Container = container;
                Grid = grid;
                Capacity = capacity;
                ColliderCount = colliderCount;
                Kernels = new SmoothingKernels(settings.SmoothingRadius);
                Spline = new CubicSpline(settings.SmoothingRadius);
            }

            public float H => Settings.SmoothingRadius;
            public float S => Settings.ParticleSpacing;
        }

        /// <summary>
        /// The cbuffer FluidConstants of every kernel, in its order (FluidConstants.g.cs and Shaders/Common/FluidConstants.cs.hlsl
        /// are generated from it). Vectors sit on 16-byte rows and scalars come in fours, so HLSL packing and std140 agree.
        /// </summary>
        public static readonly KernelConstants<Inputs> Declaration = new KernelConstants<Inputs>("FluidConstants",
            Constant.Float4("BoxMin", i => new Vector4(i.Container.Min, 0), "container corner, xyz"),
            Constant.Float4("BoxMax", i => new Vector4(i.Container.Max, 0), "opposite corner, xyz"),
            Constant.Float4("Gravity", i => new Vector4(i.Settings.Gravity, 0), "acceleration, xyz"),
            Constant.Uint("Capacity", i => (uint)i.Capacity, "slots of every per-particle buffer"),
            Constant.Uint("SortCount", i => (uint)PairSorter.PaddedCount(i.Capacity), "Capacity rounded up to a power of two: the bitonic sort's length"),
            Constant.Uint("CellCount", i => (uint)i.Grid.CellCount, "GridSize.x * GridSize.y * GridSize.z"),
            Constant.Float("CellSize", i => i.Grid.CellSize, "cell side along y and z, = SmoothingRadius"),
            Constant.Uint("GridSizeX", i => (uint)i.Grid.SizeX),
            Constant.Uint("GridSizeY", i => (uint)i.Grid.SizeY),
            Constant.Uint("GridSizeZ", i => (uint)i.Grid.SizeZ),
            Constant.Float("TimeStep", i => i.Settings.TimeStep),
            Constant.Float("SmoothingRadius", i => i.H, "h"),
            Constant.Float("SmoothingRadius2", i => i.H * i.H, "h^2"),
            Constant.Float("ParticleMass", i => i.Settings.ParticleMass, "m = rho0 * spacing^3"),
            Constant.Float("RestDensity", i => i.Settings.RestDensity, "rho0"),
            Constant.Float("Stiffness", i => i.Settings.Stiffness, "k in p = k (rho - rho0)"),
            Constant.Float("Viscosity", i => i.Settings.Viscosity, "mu"),
            Constant.Float("Restitution", i => i.Settings.Restitution, "share of normal speed kept after a wall hit"),
            Constant.Float("MinDistance", i => (float)i.Kernels.MinDistance, "below this a pair has no defined direction"),
            Constant.Float("Poly6Scale", i => (float)i.Kernels.Poly6Scale, "315 / (64 pi h^9)"),
            Constant.Float("SpikyGradientScale", i => (float)i.Kernels.SpikyGradientScale, "-45 / (pi h^6)"),
            Constant.Float("ViscosityLaplacianScale", i => (float)i.Kernels.ViscosityLaplacianScale, "45 / (pi h^6)"),
            Constant.Float("CellWidth", i => i.Grid.CellWidth, "cell side along x, CellSize / CellGrid.RowSubdivisions"),
            Constant.Float("CourantNumber", i => i.Settings.CourantNumber, "lambda of the adaptive time step"),
            Constant.Float("SoundSpeed", i => i.Settings.SoundSpeed, "the method's speed of sound: sqrt(k), Wcsph's c, 0 for Dfsph"),
            Constant.Float("ViscousTimeLimit", i => (float)Math.Min(i.Settings.ViscousTimeLimit, float.MaxValue),
                "0.125 h^2 rho0 / mu (a large number when mu = 0)"),
            Constant.Uint("AdaptiveStep", i => i.Settings.AdaptiveTimeStep ? 1u : 0u, "1: TimeStep.compute chooses dt; 0: dt = TimeStep"),
            Constant.Float("SplineScale", i => (float)i.Spline.K, "8 / (pi h^3), the cubic spline's W(0)"),
            Constant.Float("SplineGradientScale", i => (float)i.Spline.L, "48 / (pi h^3)"),
            Constant.Float("InvSmoothingRadius", i => 1f / i.H, "1 / h"),
            Constant.Float("ParticleVolume", i => (float)((double)i.S * i.S * i.S / CubicLattice.KernelSum(i.H / i.S)),
                "V = spacing^3 / the kernel sum of a cubic lattice at this h (CubicLattice.KernelSum): Dfsph's"),
            Constant.Float("KinematicViscosity", i => i.Settings.Viscosity / i.Settings.RestDensity, "nu = mu / rho0"),
            Constant.Float("WallOffset", i => (float)ContainerWalls.WallOffset(i.S, i.H),
                "how far the walls' kernel integrals sit behind the faces (ContainerWalls.WallOffset)"),
            Constant.Float("WallContactReach", i => (float)ContainerWalls.ContactReach(i.S),
                "how far from a face the walls' contact layer reaches (ContainerWalls.ContactReach)"),
            Constant.Uint("ColliderCount", i => (uint)i.ColliderCount, "colliders in the Colliders buffer (Boundaries/Colliders.hlsl)"),
            Constant.Float("ParticleSpacing", i => i.S, "s"),
            Constant.Float("CourantLength", i => i.Settings.CourantLength, "the length in the CFL limits: h, or 2 s for Dfsph (FluidSettings.CourantLength)"),
            Constant.Float("ContactMargin", i => ContactMarginShare * i.S,
                "the least distance the velocity-level contact leaves to a face (FluidConstants.ContactMarginShare)"),
            Constant.Uint("WallStepLimit", i => i.Settings.Method == PressureMethod.Dfsph ? 1u : 0u,
                "1: the clock limits how fast a particle closes on a face (TimeStep.compute; Dfsph)"));

        public static FluidConstants Create(FluidSettings settings, Box container, CellGrid grid, int capacity, int colliderCount = 0) =>
            Declaration.Pack<FluidConstants>(new Inputs(settings, container, grid, capacity, colliderCount));
    }
}
