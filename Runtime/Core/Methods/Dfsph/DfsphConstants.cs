using System;

namespace Rill.Sph.Core
{
    /// <summary>The constants of the Dfsph kernels beside the cbuffer's fields (DfsphConstants.g.cs, from DfsphSettings.Constants).</summary>
    public partial struct DfsphConstants
    {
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

        public static DfsphConstants Create(FluidSettings settings) => DfsphSettings.Constants.Pack<DfsphConstants>(settings);
    }
}
