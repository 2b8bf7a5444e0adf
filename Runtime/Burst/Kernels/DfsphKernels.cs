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
    // Shaders/Methods/Dfsph/Dfsph.compute on the CPU (Bender & Koschier 2017; the derivation is in that file and in
    // Documentation~/methods.md, "Dfsph"). The neighbour sums are bodies of NeighbourSearch.ForEach, in the kernel's order.
    static class Dfsph
    {
        public const int Threads = 128, FinishThreads = 256, MaxGroups = 32768;
        public const uint DivergenceSolve = 0, DensitySolve = 1;
        public const float WarmStartSlack = 0.01f;

        /// <summary>LocalRelaxation: the Jacobi share of a particle packed tighter than the lattice, by its fluid's own density.</summary>
        public static float LocalRelaxation(in FluidConstants c, in DfsphConstants k, float fluidDensity) =>
            k.Relaxation * min(1.0f, (float)DfsphConstants.FullSharePacking * c.RestDensity / fluidDensity);

        public static void SetRounds(bool go, uint particles, uint roundSlot, NativeArray<uint> dispatchArguments)
        {
            uint groups = (particles + Threads - 1) / Threads;
            dispatchArguments[(int)(3 * roundSlot)] = go ? groups : 0;
            dispatchArguments[(int)(3 * roundSlot + 1)] = 1;
            dispatchArguments[(int)(3 * roundSlot + 2)] = 1;
            dispatchArguments[(int)(3 * (roundSlot + 1))] = go ? 1u : 0u;
            dispatchArguments[(int)(3 * (roundSlot + 1) + 1)] = 1;
            dispatchArguments[(int)(3 * (roundSlot + 1) + 2)] = 1;
        }

        public static float RateTerm(in FluidConstants c, float3 d, float3 vij)
            => c.ParticleVolume * dot(vij, Splines.SplineGradient(c, d, sqrt(dot(d, d))));

        public static float3 PressureTerm(in FluidConstants c, float3 d, float cij)
            => c.ParticleVolume * cij * Splines.SplineGradient(c, d, sqrt(dot(d, d)));

        public static float ChebyshevWeight(in DfsphConstants k, uint round)
        {
            if (k.ChebyshevRho <= 0 || round <= k.ChebyshevStart) return 1;
            float rho = k.ChebyshevRho;
            float e = (1 - sqrt(1 - rho * rho)) / rho;
            float a = pow(e, 2.0f * (round - k.ChebyshevStart));
            return 2 / rho * e * (1 + a) / (1 + a * e * e);
        }

        public static float Complementarity(float error, float pressure) => pressure > 0 ? abs(error) : max(error, 0.0f);

        /// <summary>CompressionRate: D(rho / rho0) / Dt over the neighbours, their images and i's own, and the colliders.</summary>
        public static float CompressionRate(uint i, in NeighbourSearch search, NativeArray<float4> sortedVelocities, NativeArray<float4> boundaryTerms)
        {
            ref readonly FluidConstants c = ref search.C;
            float3 xi = search.SortedPositions[(int)i].xyz;
            float3 vi = sortedVelocities[(int)i].xyz;
            Mirrors m = Mirrors.At(c, xi);
            float4 boundary = boundaryTerms[(int)i];
            var body = new Rate { C = c, SortedPositions = search.SortedPositions, SortedVelocities = sortedVelocities, Xi = xi, Vi = vi, M = m, Sum = dot(vi, boundary.xyz) - boundary.w };
            search.ForEach(i, xi, ref body);
            float rate = body.Sum;
            for (uint subset = m.mask; subset != 0; subset = m.Next(subset))
                rate += RateTerm(c, xi - m.Image(xi, subset), vi - Mirrors.ImageVelocity(vi, subset));
            return rate;
        }

        /// <summary>NeighbourRate: neighbour j's and its images' share of the compression rate.</summary>
        struct Rate : INeighbourBody
        {
            public FluidConstants C;
            public NativeArray<float4> SortedPositions, SortedVelocities;
            public float3 Xi, Vi;
            public Mirrors M;
            public float Sum;

            public void Visit(uint j)
            {
                float3 xj = SortedPositions[(int)j].xyz, vj = SortedVelocities[(int)j].xyz;
                float rate = RateTerm(C, Xi - xj, Vi - vj);
                for (uint subset = M.mask; subset != 0; subset = M.Next(subset))
                {
                    float3 d = Xi - M.Image(xj, subset);
                    if (dot(d, d) < C.SmoothingRadius2)
                        rate += RateTerm(C, d, Vi - Mirrors.ImageVelocity(vj, subset));
                }
                Sum += rate;
            }
        }

        /// <summary>NeighbourPressure: neighbour j's and its images' push, each image carrying c_i + c_j.</summary>
        public struct Pressure : INeighbourBody
        {
            public FluidConstants C;
            public NativeArray<float4> SortedPositions;
            public NativeArray<float> Corrections;
            public float3 Xi, Dv;
            public float Ci;
            public Mirrors M;

            public void Visit(uint j)
            {
                float3 xj = SortedPositions[(int)j].xyz;
                float cij = Ci + Corrections[(int)j];
                float3 dv = PressureTerm(C, Xi - xj, cij);
                for (uint subset = M.mask; subset != 0; subset = M.Next(subset))
                {
                    float3 d = Xi - M.Image(xj, subset);
                    if (dot(d, d) < C.SmoothingRadius2)
                        dv += PressureTerm(C, d, cij);
                }
                Dv += dv;
            }
        }

        /// <summary>AddNeighbourDensity, with AddDensityAndFactorTerms.</summary>
        public struct Density : INeighbourBody
        {
            public FluidConstants C;
            public NativeArray<float4> SortedPositions;
            public float3 Xi, GradientSum;
            public Mirrors M;
            public float Fluid, Images, GradientSquares;
            public uint Count;

            public void Visit(uint j)
            {
                float3 xj = SortedPositions[(int)j].xyz;
                AddTerms(Xi - xj, ref Fluid);
                Count++;
                for (uint subset = M.mask; subset != 0; subset = M.Next(subset))
                {
                    float3 d = Xi - M.Image(xj, subset);
                    if (dot(d, d) < C.SmoothingRadius2)
                    {
                        AddTerms(d, ref Images);
                        Count++;
                    }
                }
            }

            void AddTerms(float3 d, ref float volume)
            {
                float r = sqrt(dot(d, d));
                volume += C.ParticleVolume * Splines.SplineKernel(C, r);
                float3 g = C.ParticleVolume * Splines.SplineGradient(C, d, r);
                GradientSum += g;
                GradientSquares += dot(g, g);
            }
        }

        public static NeighbourSearch Search(in FluidConstants c, NativeArray<uint> cellStarts, NativeArray<uint> neighbourList, NativeArray<float4> sortedPositions, uint words, uint particles)
            => new NeighbourSearch { C = c, CellStarts = cellStarts, NeighbourList = neighbourList, SortedPositions = sortedPositions, NeighbourListWords = words, ParticleCount = particles };
    }

    [BurstCompile]
    struct ComputeDensityAndFactor : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public DfsphConstants DfsphConstants;
        public uint NeighbourListWords;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts, NeighbourList;
        [ReadOnly] public NativeArray<float4> SortedPositions, Colliders;
        [ReadOnly] public NativeArray<float> ColliderDistances;
        public NativeArray<float> Densities, FluidDensities, Factors, DivergenceFactors;
        public NativeArray<float4> BoundaryTerms;

        public void Execute(int thread)
        {
            ref FluidConstants c = ref FluidConstants;
            uint i = (uint)thread, particles = LiveCount[0];
            if (i >= particles) return;

            float3 xi = SortedPositions[thread].xyz;
            BoundarySample wall = BoundarySample.OfColliders(c, Colliders, ColliderDistances, xi);
            Mirrors m = Mirrors.At(c, xi);

            var body = new Dfsph.Density
            {
                C = c, SortedPositions = SortedPositions, Xi = xi, M = m,
                Fluid = c.ParticleVolume * Splines.SplineKernel(c, 0), Images = 0, GradientSum = wall.gradient, GradientSquares = 0, Count = 0,
            };
            Dfsph.Search(c, CellStarts, NeighbourList, SortedPositions, NeighbourListWords, particles).ForEach(i, xi, ref body);
            for (uint subset = m.mask; subset != 0; subset = m.Next(subset))
            {
                float3 d = xi - m.Image(xi, subset);
                float r = sqrt(dot(d, d));
                body.Images += c.ParticleVolume * Splines.SplineKernel(c, r);
                body.GradientSum += 2 * c.ParticleVolume * Splines.SplineGradient(c, d, r);
            }
            float D = dot(body.GradientSum, body.GradientSum) + body.GradientSquares;
            float factor = D > 1e-6f * c.InvSmoothingRadius * c.InvSmoothingRadius ? 1 / D : 0;
            Densities[thread] = c.RestDensity * (body.Fluid + body.Images + wall.volume);
            FluidDensities[thread] = c.RestDensity * body.Fluid;
            Factors[thread] = factor;
            DivergenceFactors[thread] = body.Count >= DfsphConstants.SparseNeighbours ? factor : 0;
            BoundaryTerms[thread] = new float4(wall.gradient, wall.flux);
        }
    }

    /// <summary>BeginSolve of both solves: the warm start's corrections, gated by the compression rate.</summary>
    struct BeginSolve
    {
        public static void Run(uint solve, int thread, in FluidConstants c, in DfsphConstants k, uint words, uint roundSlot,
            NativeArray<uint> liveCount, NativeArray<uint> cellStarts, NativeArray<uint> neighbourList,
            NativeArray<float4> sortedPositions, NativeArray<float4> sortedVelocities, NativeArray<float4> boundaryTerms,
            NativeArray<float> densities, NativeArray<float> corrections, NativeArray<float> divergencePressures,
            NativeArray<float4> stepClock, NativeArray<uint4> solveStates, NativeArray<uint> dispatchArguments)
        {
            uint i = (uint)thread, particles = liveCount[0];
            if (i == 0)
            {
                solveStates[(int)solve] = new uint4(0, 0, 0, 0);
                Dfsph.SetRounds(true, particles, roundSlot, dispatchArguments);
            }
            if (i >= particles) return;
            float rate = Dfsph.CompressionRate(i, Dfsph.Search(c, cellStarts, neighbourList, sortedPositions, words, particles), sortedVelocities, boundaryTerms);
            if (solve == Dfsph.DivergenceSolve)
            {
                float4 v = sortedVelocities[thread];
                corrections[thread] = rate > 0 ? k.DivergenceWarmStart * v.w : 0;
                v.w = 0;
                sortedVelocities[thread] = v;
                divergencePressures[thread] = 0;
            }
            else
            {
                float predicted = densities[thread] / c.RestDensity + stepClock[0].x * rate;
                float4 x = sortedPositions[thread];
                corrections[thread] = predicted > 1 - Dfsph.WarmStartSlack ? k.WarmStart * x.w : 0;
                x.w = 0;
                sortedPositions[thread] = x;
            }
        }
    }

    /// <summary>BeginDivergenceSolve and BeginDensitySolve: Solve is fixed per entry point (BurstKernels), as in Dfsph.compute.</summary>
    [BurstCompile]
    struct BeginPressureSolve : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public DfsphConstants DfsphConstants;
        public uint NeighbourListWords, RoundSlot;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts, NeighbourList;
        [ReadOnly] public NativeArray<float4> BoundaryTerms, StepClock;
        [ReadOnly] public NativeArray<float> Densities;
        [NativeDisableParallelForRestriction] public NativeArray<float4> SortedPositions, SortedVelocities;
        public NativeArray<float> Corrections, DivergencePressures;
        [NativeDisableParallelForRestriction] public NativeArray<uint4> SolveStates;
        [NativeDisableParallelForRestriction] public NativeArray<uint> DispatchArguments;
        public uint Solve;

        public BeginPressureSolve For(uint solve) { Solve = solve; return this; }

        public void Execute(int thread) => BeginSolve.Run(Solve, thread, FluidConstants, DfsphConstants, NeighbourListWords, RoundSlot,
            LiveCount, CellStarts, NeighbourList, SortedPositions, SortedVelocities, BoundaryTerms, Densities, Corrections, DivergencePressures,
            StepClock, SolveStates, DispatchArguments);
    }

    /// <summary>ApplyPressure of both solves: v_i -= s (sum_j V (c_i + c_j) grad W_ij + c_i G_b).</summary>
    struct ApplyPressure
    {
        public static float3 Dv(int thread, in FluidConstants c, uint words, NativeArray<uint> liveCount, NativeArray<uint> cellStarts,
            NativeArray<uint> neighbourList, NativeArray<float4> sortedPositions, NativeArray<float4> boundaryTerms, NativeArray<float> corrections, out float ci)
        {
            uint i = (uint)thread, particles = liveCount[0];
            float3 xi = sortedPositions[thread].xyz;
            ci = corrections[thread];
            Mirrors m = Mirrors.At(c, xi);
            var body = new Dfsph.Pressure { C = c, SortedPositions = sortedPositions, Corrections = corrections, Xi = xi, Ci = ci, M = m, Dv = ci * boundaryTerms[thread].xyz };
            Dfsph.Search(c, cellStarts, neighbourList, sortedPositions, words, particles).ForEach(i, xi, ref body);
            float3 dv = body.Dv;
            for (uint subset = m.mask; subset != 0; subset = m.Next(subset))
                dv += Dfsph.PressureTerm(c, xi - m.Image(xi, subset), 2 * ci);
            return dv;
        }
    }

    [BurstCompile]
    struct ApplyDivergencePressure : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public uint NeighbourListWords;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts, NeighbourList;
        [ReadOnly] public NativeArray<float4> SortedPositions, BoundaryTerms;
        [ReadOnly] public NativeArray<float> Corrections;
        public NativeArray<float4> SortedVelocities;
        public NativeArray<float> DivergencePressures;

        public void Execute(int thread)
        {
            if (thread >= LiveCount[0]) return;
            float3 dv = ApplyPressure.Dv(thread, FluidConstants, NeighbourListWords, LiveCount, CellStarts, NeighbourList, SortedPositions, BoundaryTerms, Corrections, out float ci);
            SortedVelocities[thread] -= new float4(dv, -ci);
            DivergencePressures[thread] += ci;
        }
    }

    [BurstCompile]
    struct ApplyDensityPressure : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public uint NeighbourListWords;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts, NeighbourList;
        [ReadOnly] public NativeArray<float4> BoundaryTerms, StepClock;
        [ReadOnly] public NativeArray<float> Corrections;
        [NativeDisableParallelForRestriction] public NativeArray<float4> SortedPositions;
        public NativeArray<float4> SortedVelocities;

        public void Execute(int thread)
        {
            if (thread >= LiveCount[0]) return;
            float3 dv = ApplyPressure.Dv(thread, FluidConstants, NeighbourListWords, LiveCount, CellStarts, NeighbourList, SortedPositions, BoundaryTerms, Corrections, out float ci);
            float4 v = SortedVelocities[thread];
            SortedVelocities[thread] = new float4(v.xyz - StepClock[0].x * dv, v.w);
            float4 x = SortedPositions[thread];
            x.w += ci;
            SortedPositions[thread] = x;
        }
    }

    /// <summary>ComputeResidual of both solves, one group of Threads per Execute; SumOverGroup's tree after the threads' work.</summary>
    struct Residual
    {
        public static unsafe void Run(uint solve, int group, in FluidConstants c, in DfsphConstants k, uint words,
            NativeArray<uint> liveCount, NativeArray<uint> cellStarts, NativeArray<uint> neighbourList,
            NativeArray<float4> sortedPositions, NativeArray<float4> sortedVelocities, NativeArray<float4> boundaryTerms,
            NativeArray<float> densities, NativeArray<float> fluidDensities, NativeArray<float> factors, NativeArray<float4> stepClock,
            NativeArray<uint4> solveStates, NativeArray<float> corrections, NativeArray<float> residualSums)
        {
            uint particles = liveCount[0];
            NeighbourSearch search = Dfsph.Search(c, cellStarts, neighbourList, sortedPositions, words, particles);
            float* partialSums = stackalloc float[Dfsph.Threads];
            for (uint thread = 0; thread < Dfsph.Threads; thread++)
            {
                uint i = (uint)group * Dfsph.Threads + thread;
                float residual = 0;
                if (i < particles)
                {
                    int n = (int)i;
                    float rate = Dfsph.CompressionRate(i, search, sortedVelocities, boundaryTerms);
                    float weight = Dfsph.ChebyshevWeight(k, solveStates[(int)solve].x);
                    float last = corrections[n];
                    float relaxation = Dfsph.LocalRelaxation(c, k, fluidDensities[n]);
                    if (solve == Dfsph.DivergenceSolve)
                    {
                        float factor = factors[n];
                        float pressure = sortedVelocities[n].w;
                        if (factor > 0)
                            residual = Dfsph.Complementarity(rate, pressure);
                        corrections[n] = max(weight * relaxation * rate * factor + (weight - 1) * last, -pressure);
                    }
                    else
                    {
                        float dt = stepClock[0].x;
                        float volume = densities[n] / c.RestDensity;
                        float error = volume + dt * rate - max(1.0f, volume - min((float)DfsphConstants.MaxStepDecompression, (float)DfsphConstants.MaxDecompressionRate * dt));
                        float pressure = sortedPositions[n].w;
                        residual = Dfsph.Complementarity(error, pressure);
                        corrections[n] = max(weight * relaxation * error * factors[n] / (dt * dt) + (weight - 1) * last, -pressure);
                    }
                }
                partialSums[thread] = residual;
            }
            for (uint stride = Dfsph.Threads / 2; stride > 0; stride >>= 1)
                for (uint thread = 0; thread < stride; thread++)
                    partialSums[thread] += partialSums[thread + stride];
            residualSums[group] = partialSums[0];
        }
    }

    /// <summary>ComputeDivergenceResidual and ComputeDensityResidual: Solve is fixed per entry point (BurstKernels), as in Dfsph.compute.</summary>
    [BurstCompile]
    struct ComputeResidual : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public DfsphConstants DfsphConstants;
        public uint NeighbourListWords;
        [ReadOnly] public NativeArray<uint> LiveCount, CellStarts, NeighbourList;
        [ReadOnly] public NativeArray<float4> SortedPositions, SortedVelocities, BoundaryTerms, StepClock;
        [ReadOnly] public NativeArray<float> Densities, FluidDensities, Factors, DivergenceFactors;
        [ReadOnly] public NativeArray<uint4> SolveStates;
        [NativeDisableParallelForRestriction] public NativeArray<float> Corrections, ResidualSums;
        public uint Solve;

        public ComputeResidual For(uint solve) { Solve = solve; return this; }

        public void Execute(int group) => Residual.Run(Solve, group, FluidConstants, DfsphConstants, NeighbourListWords,
            LiveCount, CellStarts, NeighbourList, SortedPositions, SortedVelocities, BoundaryTerms, Densities, FluidDensities,
            Solve == Dfsph.DivergenceSolve ? DivergenceFactors : Factors, StepClock, SolveStates, Corrections, ResidualSums);
    }

    /// <summary>FinishIteration of both solves: one group of FinishThreads.</summary>
    struct Finish
    {
        public static unsafe void Run(uint solve, in DfsphConstants k, uint roundSlot, uint plannedRounds, NativeArray<uint> liveCount,
            NativeArray<float> residualSums, NativeArray<float4> stepClock, NativeArray<uint4> solveStates, NativeArray<uint4> solveStats,
            NativeArray<uint> dispatchArguments)
        {
            uint particles = liveCount[0];
            uint4 state = solveStates[(int)solve];
            uint groups = (particles + Dfsph.Threads - 1) / Dfsph.Threads;
            float* partialSums = stackalloc float[Dfsph.FinishThreads];
            for (uint thread = 0; thread < Dfsph.FinishThreads; thread++)
            {
                float sum = 0;
                for (uint g = thread; g < Dfsph.MaxGroups; g += Dfsph.FinishThreads)
                {
                    if (g >= groups) break;
                    sum += residualSums[(int)g];
                }
                partialSums[thread] = sum;
            }
            for (uint stride = Dfsph.FinishThreads / 2; stride > 0; stride >>= 1)
                for (uint thread = 0; thread < stride; thread++)
                    partialSums[thread] += partialSums[thread + stride];

            bool divergence = solve == Dfsph.DivergenceSolve;
            float error = partialSums[0] / max(particles, 1u);
            if (divergence) error *= stepClock[0].x;
            uint minimum = divergence ? k.MinDivergenceIterations : k.MinDensityIterations;
            if (state.x == 0)
                state.w = asuint(error);
            state.z = asuint(error);
            if (error <= (divergence ? k.MaxDivergenceError : k.MaxDensityError) && state.x >= minimum)
                state.y = 1;
            else if (state.x >= k.MaxIterations)
                state.y = 2;
            else if (state.x >= plannedRounds)
                state.y = 3;
            else
                state.x += 1;
            solveStates[(int)solve] = state;

            if (state.y != 0)
            {
                Dfsph.SetRounds(false, particles, roundSlot, dispatchArguments);
                uint4 stats = solveStats[(int)solve];
                stats.x += state.x;
                stats.y = max(stats.y, state.x);
                stats.z += state.y == 2 ? 1u : 0u;
                stats.w += state.y == 3 ? 1u : 0u;
                solveStats[(int)solve] = stats;
            }
        }
    }

    /// <summary>FinishDivergenceIteration and FinishDensityIteration: Solve is fixed per entry point (BurstKernels), as in Dfsph.compute.</summary>
    [BurstCompile]
    struct FinishIteration : IJobParallelFor
    {
        public DfsphConstants DfsphConstants;
        public uint RoundSlot, PlannedRounds;
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float> ResidualSums;
        [ReadOnly] public NativeArray<float4> StepClock;
        [NativeDisableParallelForRestriction] public NativeArray<uint4> SolveStates, SolveStats;
        [NativeDisableParallelForRestriction] public NativeArray<uint> DispatchArguments;
        public uint Solve;

        public FinishIteration For(uint solve) { Solve = solve; return this; }

        public void Execute(int group) => Finish.Run(Solve, DfsphConstants, RoundSlot, PlannedRounds, LiveCount, ResidualSums, StepClock, SolveStates, SolveStats, DispatchArguments);
    }

    [BurstCompile]
    struct PredictVelocity : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> Forces, StepClock;
        [ReadOnly] public NativeArray<float> Densities;
        public NativeArray<float4> SortedVelocities, PredictedVelocities;

        public void Execute(int i)
        {
            if (i >= LiveCount[0]) return;
            float3 a = Forces[i].xyz / Densities[i] + Hlsl.xyz(FluidConstants.Gravity);
            float4 v = SortedVelocities[i];
            float3 predicted = v.xyz + StepClock[0].x * a;
            SortedVelocities[i] = new float4(predicted, v.w);
            PredictedVelocities[i] = new float4(predicted, 0);
        }
    }

    [BurstCompile]
    struct MeasurePressureAcceleration : IJobParallelFor
    {
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> SortedVelocities, PredictedVelocities, StepClock;
        [NativeDisableParallelForRestriction] public NativeArray<uint> PressureAccelerationPeak;

        public void Execute(int i)
        {
            float dt = StepClock[0].x;
            if (i >= LiveCount[0] || dt <= 0) return;
            float3 a = (SortedVelocities[i].xyz - PredictedVelocities[i].xyz) / dt;
            uint squared = asuint(dot(a, a));
            if (squared > PressureAccelerationPeak[0])
                Hlsl.InterlockedMax(PressureAccelerationPeak, 0, squared);
        }
    }
}
