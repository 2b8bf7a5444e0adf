using System;
using System.Runtime.InteropServices;

namespace Rill.Sph.Core
{
    /// <summary>The cbuffer DfsphConstants of Shaders/Methods/Dfsph/DfsphConstants.hlsl, field for field.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct DfsphConstants
    {
        public float MaxDensityError;
        public float MaxDivergenceError;
        public float WarmStart;
        public uint MaxIterations;

        public uint MinDensityIterations;
        public uint MinDivergenceIterations;
        public float DivergenceWarmStart;
        public uint SparseNeighbours;

        public float Relaxation;
        public float ChebyshevRho;
        public uint ChebyshevStart;
        public uint DfsphPadding0;

        /// <summary>
        /// omega = min(1/2, RelaxationMargin / CubicLattice.JacobiBound(h / s)), the share of each Jacobi correction both
        /// solves take: 1/2 up to h = 2 s (0.497 there), 0.32 at 2.5 s, 0.19 at 3 s. Every lattice mode then shrinks by at
        /// least a factor -0.4 per iteration, where a fixed 1/2 made the solves diverge from h = 2.45 s on. 1/2 is the
        /// most that was measured safe near walls and in disordered fluid: 0.70 at h = 1.5 s let a block at rest reach
        /// four times the speed it reaches with 1/2 (DfsphSolveTests).
        /// </summary>
        public const double RelaxationMargin = 1.4;

        /// <summary>
        /// MAX_STEP_DECOMPRESSION and MAX_DECOMPRESSION_RATE: the constant-density solve takes back at most this much
        /// compression in a substep, and at most the rate (per second) times dt (methods.md, "Decompression at a rate").
        /// </summary>
        public const double MaxStepDecompression = 0.1, MaxDecompressionRate = 100;

        /// <summary>
        /// FULL_SHARE_PACKING: up to this fluid density (in rho0) a particle takes the lattice's omega, above it omega times
        /// this over its density (methods.md, "Relaxation follows the packing").
        /// </summary>
        public const double FullSharePacking = 1.2;

        static double boundRatio = double.NaN, bound;

        /// <summary>omega for h = ratio s (RelaxationMargin); the last ratio's bound is kept, so ApplySettings pays nothing.</summary>
        public static double RelaxationFor(double ratio)
        {
            if (ratio != boundRatio)
            {
                bound = CubicLattice.JacobiBound(ratio);
                boundRatio = ratio;
            }
            return Math.Min(0.5, RelaxationMargin / bound);
        }

        public static DfsphConstants Create(FluidSettings settings)
        {
            DfsphSettings s = settings.Dfsph;
            return new DfsphConstants
        {
            MaxDensityError = s.MaxDensityError,
            MaxDivergenceError = s.MaxDivergenceError,
            WarmStart = s.WarmStart,
            MaxIterations = (uint)s.MaxIterations,
            MinDensityIterations = (uint)s.MinDensityIterations,
            MinDivergenceIterations = (uint)s.MinDivergenceIterations,
            DivergenceWarmStart = s.DivergenceWarmStart,
            SparseNeighbours = (uint)DfsphSettings.SparseNeighbours(settings.SmoothingRadius / settings.ParticleSpacing),
            Relaxation = (float)RelaxationFor(settings.SmoothingRadius / settings.ParticleSpacing),
            ChebyshevRho = s.ChebyshevRho,
            ChebyshevStart = (uint)s.ChebyshevStart,
            };
        }
    }
}
