#ifndef RILL_VISCOSITY_INCLUDED
#define RILL_VISCOSITY_INCLUDED

#include "../Common/FluidConstants.hlsl"

// One neighbour's share of the viscous acceleration of Morris, Fox & Zhu 1997 in the form of
// Monaghan 2005 (eq. 6.4 with d = 3): 2 (d + 2) nu (m / rho_j) (v_ij . x_ij) / (r^2 + 0.01 h^2) grad W_ij.
// It exchanges momentum along the line of centres only, so it conserves angular momentum, and it
// stays stable at water's viscosity, where the Laplacian of Müller et al. needs honey.
float3 ViscousAcceleration(float3 xij, float3 vij, float r2, float3 gradient, float densityJ)
{
    return 10 * KinematicViscosity * ParticleMass / densityJ * dot(vij, xij) / (r2 + 0.01 * SmoothingRadius2) * gradient;
}

#endif
