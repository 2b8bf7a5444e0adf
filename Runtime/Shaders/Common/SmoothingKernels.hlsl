#ifndef RILL_SMOOTHING_KERNELS_INCLUDED
#define RILL_SMOOTHING_KERNELS_INCLUDED

#include "FluidConstants.hlsl"

// Smoothing kernels of Müller, Charypar & Gross 2003. Rill.Sph.Core.SmoothingKernels
// is the same code in double precision.

// Eq. 20: W_poly6(r) = 315 / (64 pi h^9) (h^2 - r^2)^3; takes r^2 so density needs no sqrt.
float Poly6(float r2)
{
    float q = max(SmoothingRadius2 - r2, 0.0);
    return Poly6Scale * q * q * q;
}

// Eq. 21 differentiated: grad W_spiky(d) = -45 / (pi h^6) (h - r)^2 d / r, d = x_i - x_j.
// At r = 0 the direction is undefined; max() makes the gradient fade to zero there.
float3 SpikyGradient(float3 d, float r)
{
    float q = max(SmoothingRadius - r, 0.0);
    return SpikyGradientScale * q * q / max(r, MinDistance) * d;
}

// The Laplacian of W_viscosity (eq. 22): 45 / (pi h^6) (h - r).
float ViscosityLaplacian(float r)
{
    return ViscosityLaplacianScale * max(SmoothingRadius - r, 0.0);
}

// Eq. 12, the linear equation of state.
float Pressure(float density)
{
    return Stiffness * (density - RestDensity);
}

#endif
