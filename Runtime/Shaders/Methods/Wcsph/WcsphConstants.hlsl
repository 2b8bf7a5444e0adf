#ifndef RILL_WCSPH_CONSTANTS_INCLUDED
#define RILL_WCSPH_CONSTANTS_INCLUDED

// Mirrored by Rill.Sph.Core.WcsphConstants; a host test checks the layout.
cbuffer WcsphConstants
{
    float TaitStiffness;        // B = rho0 c^2 / 7
    float WcsphPadding0;
    float WcsphPadding1;
    float WcsphPadding2;
};

#endif
