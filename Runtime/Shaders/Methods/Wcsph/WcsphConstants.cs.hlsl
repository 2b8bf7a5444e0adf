#ifndef RILL_WCSPH_CONSTANTS_CS_INCLUDED
#define RILL_WCSPH_CONSTANTS_CS_INCLUDED

// Generated from Rill.Sph.Core.WcsphSettings.Constants by KernelConstantsTests (RILL_REGENERATE=1 rewrites it); edit the declaration, not this file.
cbuffer WcsphConstants
{
    float  TaitStiffness;           // B = rho0 c^2 / 7
    uint   WcsphPadding0;
    uint   WcsphPadding1;
    uint   WcsphPadding2;
};

#endif
