#ifndef RILL_DFSPH_CONSTANTS_CS_INCLUDED
#define RILL_DFSPH_CONSTANTS_CS_INCLUDED

// Generated from Rill.Sph.Core.DfsphSettings.Constants by KernelConstantsTests (RILL_REGENERATE=1 rewrites it); edit the declaration, not this file.
cbuffer DfsphConstants
{
    float  MaxDensityError;         // stop: mean residual of rho* / rho0 - 1 (Complementarity in Dfsph.compute)
    float  MaxDivergenceError;      // stop: dt * mean residual of D(rho / rho0) / Dt
    float  WarmStart;               // share of the last substep's pressure the constant-density solve starts from
    uint   MaxIterations;           // most iterations of either solve

    uint   MinDensityIterations;    // fewest iterations of the constant-density solve
    uint   MinDivergenceIterations; // fewest iterations of the divergence-free solve
    float  DivergenceWarmStart;     // share of the last substep's pressure the divergence-free solve starts from
    uint   SparseNeighbours;        // fewer neighbours (images included) and the divergence-free solve leaves a particle out

    float  Relaxation;              // omega: the share of each Jacobi correction both solves take (DfsphConstants.RelaxationFor)
    float  ChebyshevRho;            // the Chebyshev semi-iteration's spectral radius estimate; 0: plain Jacobi
    uint   ChebyshevStart;          // plain rounds before the semi-iteration starts
    uint   DfsphPadding0;
};

#endif
