#ifndef RILL_DFSPH_CONSTANTS_INCLUDED
#define RILL_DFSPH_CONSTANTS_INCLUDED

// Mirrored by Rill.Sph.Core.DfsphConstants; a host test checks the layout.
cbuffer DfsphConstants
{
    float MaxDensityError;          // stop: mean max(rho* / rho0 - 1, 0)
    float MaxDivergenceError;       // stop: dt * mean max(D(rho / rho0) / Dt, 0)
    float WarmStart;                // share of the last substep's pressure each solve starts from
    uint  MaxIterations;

    uint  MinDensityIterations;
    uint  MinDivergenceIterations;
    uint  DfsphPadding0;
    uint  DfsphPadding1;
};

#endif
