#ifndef RILL_FLUID_CONSTANTS_INCLUDED
#define RILL_FLUID_CONSTANTS_INCLUDED

// The cbuffer every kernel reads, generated from Rill.Sph.Core.FluidConstants.Declaration.
#include "FluidConstants.cs.hlsl"

// The live particle count, on the GPU: emitters append and drains remove particles within a frame that
// the CPU does not wait for (FluidSolver.Advance), so a kernel reads it here, and indirect dispatches
// are sized by it. Only Time/Frame.compute writes it.
#ifdef RILL_WRITES_LIVE_COUNT
RWStructuredBuffer<uint> LiveCount;
#else
StructuredBuffer<uint> LiveCount;
#endif
#define ParticleCount (LiveCount[0])

#endif
