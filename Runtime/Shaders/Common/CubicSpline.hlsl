#ifndef RILL_CUBIC_SPLINE_INCLUDED
#define RILL_CUBIC_SPLINE_INCLUDED

#include "FluidConstants.hlsl"

// The cubic spline of Monaghan 1992 with support h, the kernel of Wcsph and Dfsph
// (Documentation~/methods.md, "Kernels"). Rill.Sph.Core.CubicSpline is the same code in double.

float SplineKernel(float r)
{
    float q = r * InvSmoothingRadius;
    if (q <= 0.5)
        return SplineScale * (6 * q * q * (q - 1) + 1);
    float t = max(1 - q, 0.0);
    return 2 * SplineScale * t * t * t;
}

// grad_i W(d), d = x_i - x_j. The inner piece needs no division by r, so coincident
// particles get a zero gradient instead of a NaN.
float3 SplineGradient(float3 d, float r)
{
    float q = r * InvSmoothingRadius;
    if (q <= 0.5)
        return SplineGradientScale * InvSmoothingRadius * InvSmoothingRadius * (3 * q - 2) * d;
    float t = max(1 - q, 0.0);
    return -SplineGradientScale * InvSmoothingRadius * t * t / r * d;
}

#endif
