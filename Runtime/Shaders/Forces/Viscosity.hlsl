#ifndef RILL_VISCOSITY_INCLUDED
#define RILL_VISCOSITY_INCLUDED

#include "../Common/FluidConstants.hlsl"

// One neighbour's share of the viscous acceleration of Morris, Fox & Zhu 1997 (eq. 8):
// m (mu_i + mu_j) / (rho_i rho_j) (x_ij . grad W_ij) / (r^2 + 0.01 h^2) v_ij, with mu = nu rho0.
// Symmetric in i and j, so it conserves momentum; the 0.01 h^2 keeps close pairs finite; and it
// stays stable at water's viscosity, where the Laplacian of Müller et al. needs honey.
float3 ViscousAcceleration(float3 xij, float3 vij, float r2, float3 gradient, float densityI, float densityJ)
{
    float mu = KinematicViscosity * RestDensity;
    return ParticleMass * 2 * mu / (densityI * densityJ) * dot(xij, gradient) / (r2 + 0.01 * SmoothingRadius2) * vij;
}

#endif
