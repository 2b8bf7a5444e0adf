// The fields are the kernel's resources, set by name by BurstBinding when it is dispatched.
#pragma warning disable CS0649

using Rill.Sph.Core;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;
using static Unity.Mathematics.math;

namespace Rill.Sph.Kernels
{
    // Shaders/Methods/Muller2003 (Density.compute, Forces.compute) and Methods/Wcsph/Wcsph.compute on the CPU.
    static class Methods
    {
        public const int Threads = 128;

        public static float TaitPressure(in FluidConstants c, in WcsphConstants w, float density)
        {
            float ratio = density / c.RestDensity;
            float ratio2 = ratio * ratio;
            float ratio7 = ratio2 * ratio2 * ratio2 * ratio;
            return max(w.TaitStiffness * (ratio7 - 1), 0.0f);
        }
    }

    /// <summary>Muller2003's ComputeDensity: poly6 over every candidate (eq. 3), listing the neighbours on the way.</summary>
    [BurstCompile]
    struct Muller2003Density : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public uint NeighbourListWords;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts;
        [ReadOnly] public NativeArray<float4> SortedPositions;
        [NativeDisableParallelForRestriction] public NativeArray<uint> NeighbourList;
        public NativeArray<float> Densities;

        struct Poly6Sum : ICandidate
        {
            public FluidConstants C;
            public float Sum;

            public void Visit(uint j, float3 d) => Sum += Splines.Poly6(C, dot(d, d));
        }

        public void Execute(int thread)
        {
            uint i = (uint)thread, particles = LiveCount[0];
            if (i >= particles) return;

            var search = new NeighbourSearch { C = FluidConstants, CellStarts = CellStarts, NeighbourList = NeighbourList, SortedPositions = SortedPositions, NeighbourListWords = NeighbourListWords, ParticleCount = particles };
            var sum = new Poly6Sum { C = FluidConstants, Sum = 0 };
            search.List(i, SortedPositions[thread].xyz, ref sum);
            Densities[thread] = FluidConstants.ParticleMass * sum.Sum;
        }
    }

    /// <summary>Muller2003's AddPressureForces: the symmetrised pressure force density (eq. 10).</summary>
    [BurstCompile]
    struct Muller2003Pressure : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public uint NeighbourListWords;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts, NeighbourList;
        [ReadOnly] public NativeArray<float4> SortedPositions;
        [ReadOnly] public NativeArray<float> Densities;
        public NativeArray<float4> Forces;

        struct Term : INeighbourBody
        {
            public FluidConstants C;
            public NativeArray<float4> SortedPositions;
            public NativeArray<float> Densities;
            public float3 Xi, Force;
            public float Pi;

            public void Visit(uint j)
            {
                float3 d = Xi - SortedPositions[(int)j].xyz;
                float rhoj = Densities[(int)j];
                Force += -(Pi + Splines.Pressure(C, rhoj)) / (2 * rhoj) * Splines.SpikyGradient(C, d, sqrt(dot(d, d)));
            }
        }

        public void Execute(int thread)
        {
            uint i = (uint)thread, particles = LiveCount[0];
            if (i >= particles) return;

            var search = new NeighbourSearch { C = FluidConstants, CellStarts = CellStarts, NeighbourList = NeighbourList, SortedPositions = SortedPositions, NeighbourListWords = NeighbourListWords, ParticleCount = particles };
            var body = new Term { C = FluidConstants, SortedPositions = SortedPositions, Densities = Densities, Xi = SortedPositions[thread].xyz, Pi = Splines.Pressure(FluidConstants, Densities[thread]), Force = 0 };
            search.ForEach(i, body.Xi, ref body);
            Forces[thread] += new float4(FluidConstants.ParticleMass * body.Force, 0);
        }
    }

    /// <summary>Wcsph's ComputeDensity: the spline sum, the walls' volume, and the Tait pressure (Becker & Teschner 2007, eq. 7).</summary>
    [BurstCompile]
    struct WcsphDensity : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public WcsphConstants WcsphConstants;
        public uint NeighbourListWords;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts, NeighbourList;
        [ReadOnly] public NativeArray<float4> SortedPositions, Colliders;
        [ReadOnly] public NativeArray<float> ColliderDistances;
        public NativeArray<float> Densities, Pressures;
        public NativeArray<float4> BoundaryTerms;

        struct KernelSum : INeighbourBody
        {
            public FluidConstants C;
            public NativeArray<float4> SortedPositions;
            public float3 Xi;
            public float Sum;

            public void Visit(uint j)
            {
                float3 d = Xi - SortedPositions[(int)j].xyz;
                Sum += Splines.SplineKernel(C, sqrt(dot(d, d)));
            }
        }

        public void Execute(int thread)
        {
            ref FluidConstants c = ref FluidConstants;
            uint i = (uint)thread, particles = LiveCount[0];
            if (i >= particles) return;

            float3 xi = SortedPositions[thread].xyz;
            BoundarySample wall = BoundarySample.OfBoundaries(c, Colliders, ColliderDistances, xi);
            var search = new NeighbourSearch { C = c, CellStarts = CellStarts, NeighbourList = NeighbourList, SortedPositions = SortedPositions, NeighbourListWords = NeighbourListWords, ParticleCount = particles };
            var body = new KernelSum { C = c, SortedPositions = SortedPositions, Xi = xi, Sum = Splines.SplineKernel(c, 0) };
            search.ForEach(i, xi, ref body);
            float density = c.ParticleMass * body.Sum + c.RestDensity * wall.volume;
            Densities[thread] = density;
            Pressures[thread] = Methods.TaitPressure(c, WcsphConstants, density);
            BoundaryTerms[thread] = new float4(wall.gradient, wall.flux);
        }
    }

    /// <summary>Wcsph's AddPressureForces: the symmetric pressure gradient (eq. 6), the walls mirroring p_i / rho_i^2.</summary>
    [BurstCompile]
    struct WcsphPressure : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public uint NeighbourListWords;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts, NeighbourList;
        [ReadOnly] public NativeArray<float4> SortedPositions, BoundaryTerms;
        [ReadOnly] public NativeArray<float> Densities, Pressures;
        public NativeArray<float4> Forces;

        struct Acceleration : INeighbourBody
        {
            public FluidConstants C;
            public NativeArray<float4> SortedPositions;
            public NativeArray<float> Densities, Pressures;
            public float3 Xi, A;
            public float PressureTermI;

            public void Visit(uint j)
            {
                float3 d = Xi - SortedPositions[(int)j].xyz;
                float rhoj = Densities[(int)j];
                A += -C.ParticleMass * (PressureTermI + Pressures[(int)j] / (rhoj * rhoj)) * Splines.SplineGradient(C, d, sqrt(dot(d, d)));
            }
        }

        public void Execute(int thread)
        {
            ref FluidConstants c = ref FluidConstants;
            uint i = (uint)thread, particles = LiveCount[0];
            if (i >= particles) return;

            float3 xi = SortedPositions[thread].xyz;
            float rhoi = Densities[thread];
            float pressureTermI = Pressures[thread] / (rhoi * rhoi);
            var search = new NeighbourSearch { C = c, CellStarts = CellStarts, NeighbourList = NeighbourList, SortedPositions = SortedPositions, NeighbourListWords = NeighbourListWords, ParticleCount = particles };
            var body = new Acceleration
            {
                C = c, SortedPositions = SortedPositions, Densities = Densities, Pressures = Pressures, Xi = xi, PressureTermI = pressureTermI,
                A = -2 * c.RestDensity * pressureTermI * BoundaryTerms[thread].xyz,
            };
            search.ForEach(i, xi, ref body);
            Forces[thread] += new float4(rhoi * body.A, 0);
        }
    }
}
