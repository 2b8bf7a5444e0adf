// Generated from Rill.Sph.Core.DfsphSettings.Constants by KernelConstantsTests (RILL_REGENERATE=1 rewrites it); edit the declaration, not this file.
using System.Runtime.InteropServices;

namespace Rill.Sph.Core
{
    /// <summary>The cbuffer DfsphConstants of Shaders/Methods/Dfsph/DfsphConstants.cs.hlsl, field for field.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public partial struct DfsphConstants
    {
        /// <summary>stop: mean residual of rho* / rho0 - 1 (Complementarity in Dfsph.compute)</summary>
        public float MaxDensityError;
        /// <summary>stop: dt * mean residual of D(rho / rho0) / Dt</summary>
        public float MaxDivergenceError;
        /// <summary>share of the last substep's pressure the constant-density solve starts from</summary>
        public float WarmStart;
        /// <summary>most iterations of either solve</summary>
        public uint MaxIterations;

        /// <summary>fewest iterations of the constant-density solve</summary>
        public uint MinDensityIterations;
        /// <summary>fewest iterations of the divergence-free solve</summary>
        public uint MinDivergenceIterations;
        /// <summary>share of the last substep's pressure the divergence-free solve starts from</summary>
        public float DivergenceWarmStart;
        /// <summary>fewer neighbours (images included) and the divergence-free solve leaves a particle out</summary>
        public uint SparseNeighbours;

        /// <summary>omega: the share of each Jacobi correction both solves take (DfsphConstants.RelaxationFor)</summary>
        public float Relaxation;
        /// <summary>the Chebyshev semi-iteration's spectral radius estimate; 0: plain Jacobi</summary>
        public float ChebyshevRho;
        /// <summary>plain rounds before the semi-iteration starts</summary>
        public uint ChebyshevStart;
        public uint DfsphPadding0;
    }
}
