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
    // Shaders/Forces/Viscosity.compute on the CPU: its two kernels share the file's resources, as the fields here;
    // the entry point fixes which one runs (BurstKernels).
    [BurstCompile]
    struct AddViscosityForces : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public uint NeighbourListWords;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts, NeighbourList;
        [ReadOnly] public NativeArray<float4> SortedPositions, SortedVelocities;
        [ReadOnly] public NativeArray<float> Densities;
        public NativeArray<float4> Forces;
        public uint LaplacianKernel;

        public AddViscosityForces Of(bool laplacian) { LaplacianKernel = laplacian ? 1u : 0u; return this; }

        // Morris, Fox & Zhu 1997, eq. 8, as MorrisAcceleration.
        struct Morris : INeighbourBody
        {
            public FluidConstants C;
            public NativeArray<float4> SortedPositions, SortedVelocities;
            public NativeArray<float> Densities;
            public float3 Xi, Vi, A;
            public float Rhoi;

            public void Visit(uint j)
            {
                float3 xij = Xi - SortedPositions[(int)j].xyz;
                float3 vij = Vi - SortedVelocities[(int)j].xyz;
                float rhoj = Densities[(int)j];
                float r2 = dot(xij, xij);
                float mu = C.KinematicViscosity * C.RestDensity;
                A += C.ParticleMass * 2 * mu / (Rhoi * rhoj) * dot(xij, Splines.SplineGradient(C, xij, sqrt(r2))) / (r2 + 0.01f * C.SmoothingRadius2) * vij;
            }
        }

        // Müller, Charypar & Gross 2003, eq. 14 before the factor m mu, as LaplacianTerm.
        struct Laplacian : INeighbourBody
        {
            public FluidConstants C;
            public NativeArray<float4> SortedPositions, SortedVelocities;
            public NativeArray<float> Densities;
            public float3 Xi, Vi, Sum;

            public void Visit(uint j)
            {
                float3 xij = Xi - SortedPositions[(int)j].xyz;
                float3 vji = SortedVelocities[(int)j].xyz - Vi;
                Sum += vji / Densities[(int)j] * Splines.ViscosityLaplacian(C, sqrt(dot(xij, xij)));
            }
        }

        public void Execute(int thread)
        {
            uint i = (uint)thread;
            uint particles = LiveCount[0];
            if (i >= particles) return;
            var search = new NeighbourSearch { C = FluidConstants, CellStarts = CellStarts, NeighbourList = NeighbourList, SortedPositions = SortedPositions, NeighbourListWords = NeighbourListWords, ParticleCount = particles };
            if (LaplacianKernel != 0)
                AddLaplacianViscosity(thread, search);
            else
                AddViscosity(thread, search);
        }

        // AddViscosity: Morris et al.'s term, the force density rho_i a_i.
        void AddViscosity(int thread, NeighbourSearch search)
        {
            var body = new Morris
            {
                C = FluidConstants, SortedPositions = SortedPositions, SortedVelocities = SortedVelocities, Densities = Densities,
                Xi = SortedPositions[thread].xyz, Vi = SortedVelocities[thread].xyz, Rhoi = Densities[thread], A = 0,
            };
            search.ForEach((uint)thread, body.Xi, ref body);
            Forces[thread] += new float4(body.Rhoi * body.A, 0);
        }

        // AddLaplacianViscosity: the seed's term, mu m sum_j (v_j - v_i) / rho_j Laplacian W.
        void AddLaplacianViscosity(int thread, NeighbourSearch search)
        {
            var body = new Laplacian
            {
                C = FluidConstants, SortedPositions = SortedPositions, SortedVelocities = SortedVelocities, Densities = Densities,
                Xi = SortedPositions[thread].xyz, Vi = SortedVelocities[thread].xyz, Sum = 0,
            };
            search.ForEach((uint)thread, body.Xi, ref body);
            Forces[thread] += new float4(FluidConstants.ParticleMass * (FluidConstants.Viscosity * body.Sum), 0);
        }
    }
}
