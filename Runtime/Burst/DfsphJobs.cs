using Rill.Sph.Core;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;
using static Unity.Mathematics.math;

namespace Rill.Sph
{
    // Shaders/Methods/Dfsph/Dfsph.compute and Shaders/Forces/Viscosity.compute as Burst jobs, kernel for
    // kernel: divergence-free SPH of Bender & Koschier 2017 in the density-normalised form of
    // Documentation~/methods.md, "Dfsph". Where the jobs differ from the kernels, the job system's rule
    // forces it: a parallel job writes only its own index and reads other indices only through [ReadOnly]
    // fields. So the constant-density solve's pressure K lives in Kappa during the substep (the kernels keep
    // it in SortedPositions.w, which ApplyPressure reads at every neighbour), and each residual is kept per
    // particle for FinishIteration to sum (the kernels sum per group first).

    /// <summary>The #defines of Dfsph.compute the jobs share, each in this one place: change them with the shader.</summary>
    static class DfsphDefines
    {
        /// <summary>
        /// RELAXATION: the share of each Jacobi correction the constant-density solve takes. Its corrections have
        /// both signs (the pressure may fall where the warm start overshot), and full steps then overshoot and diverge.
        /// </summary>
        public const float Relaxation = 0.5f;

        /// <summary>
        /// MAX_DECOMPRESSION_RATE: how fast (per second) the solve may remove compression. A larger error removed in
        /// one jump would set speeds of error h / dt, through the CFL condition ever shorter steps, and the solve ran away.
        /// </summary>
        public const float MaxDecompressionRate = 25f;

        /// <summary>DIVERGENCE_SOLVE and DENSITY_SOLVE: which solve a job serves, and its slot in SolveStates.</summary>
        public const int DivergenceSolve = 0, DensitySolve = 1;

        /// <summary>
        /// The walls' share of one pressure apply, c_i G_b (ApplyPressure's ci * BoundaryTerms[i].xyz): the wall
        /// answers the particle with its own correction. D_i in ComputeDensityAndFactorJob is the response to
        /// exactly this push (methods.md, "Dfsph" step 1): change both together.
        /// </summary>
        public static float3 WallPush(float ci, float3 wallGradient) => ci * wallGradient;
    }

    /// <summary>One solve's progress, the uint4 of SolveStates in Dfsph.compute less its first error, which nothing here reads.</summary>
    struct SolveState
    {
        /// <summary>Applies counted so far, warm start excluded.</summary>
        public uint Rounds;
        /// <summary>Going, Converged or AtMaxIterations.</summary>
        public uint Stop;
        /// <summary>The error of the last residual.</summary>
        public float Error;

        public const uint Going = 0, Converged = 1, AtMaxIterations = 2;
    }

    /// <summary>
    /// ComputeDensityAndFactor: rho~_i = sum_j V W_ij + Gamma_b and the factor 1 / D_i, D_i = |G_i|^2 + sum_j |V grad W_ij|^2,
    /// alpha_i of Bender &amp; Koschier 2017 (eq. 8) for the density normalised by rho0.
    /// </summary>
    [BurstCompile]
    struct ComputeDensityAndFactorJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<float4> SortedPositions;
        [ReadOnly] public NativeArray<int> CellStarts;
        [WriteOnly] public NativeArray<float> Densities;
        [WriteOnly] public NativeArray<float> Factors;
        [WriteOnly] public NativeArray<float4> BoundaryTerms;
        public SphMath M;

        public void Execute(int i)
        {
            float3 xi = SortedPositions[i].xyz;
            int3 cell = M.CellOf(xi);
            BoundarySample wall = M.SampleContainer(xi);

            float volume = wall.Volume;
            float3 gradientSum = wall.Gradient;
            float gradientSquares = 0;
            for (int dz = -1; dz <= 1; dz++)
            for (int dy = -1; dy <= 1; dy++)
            {
                int2 row = M.NeighbourRow(xi, cell, dy, dz, CellStarts);
                for (int j = row.x; j < row.y; j++)
                {
                    float3 d = xi - SortedPositions[j].xyz;
                    float r2 = dot(d, d);
                    if (r2 >= M.SmoothingRadius2) continue;
                    float r = sqrt(r2);
                    volume += M.ParticleVolume * M.SplineKernel(r);
                    if (j == i) continue;
                    float3 g = M.ParticleVolume * M.SplineGradient(d, r);
                    gradientSum += g;
                    gradientSquares += dot(g, g);
                }
            }
            float D = dot(gradientSum, gradientSum) + gradientSquares;
            Densities[i] = M.RestDensity * volume;
            // A lone particle has no pressure.
            Factors[i] = D > 1e-6f * M.InvSmoothingRadius * M.InvSmoothingRadius ? 1 / D : 0;
            // w: the moving boundaries' flux sum_b v_b . G_b, as in Dfsph.compute; the container, the only boundary here, stands still.
            BoundaryTerms[i] = float4(wall.Gradient, 0);
        }
    }

    /// <summary>
    /// BeginSolve: the constant-density solve starts from WarmStart times the pressure it ended with last substep
    /// (a fluid at rest keeps its pressure); the divergence-free solve starts cold, since what it applies is an
    /// impulse and applying last step's again would push. The solve's state is reset by the scheduler.
    /// </summary>
    [BurstCompile]
    struct BeginSolveJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<float4> SortedPositions;
        [WriteOnly] public NativeArray<float> Corrections;
        [WriteOnly] public NativeArray<float> Kappa;
        public DfsphConstants D;
        public int Solve;

        public void Execute(int i)
        {
            if (Solve == DfsphDefines.DivergenceSolve)
            {
                Corrections[i] = 0;
            }
            else
            {
                Corrections[i] = D.WarmStart * SortedPositions[i].w;
                Kappa[i] = 0;
            }
        }
    }

    /// <summary>
    /// ApplyPressure: v_i -= s (sum_j V (c_i + c_j) grad W_ij + c_i G_b), s = 1 for the divergence solve and dt for
    /// the density solve, whose c_i add up to its pressure K_i. Symmetric in i and j, so momentum is kept apart
    /// from what the walls take.
    /// </summary>
    [BurstCompile]
    struct ApplyPressureJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<float4> SortedPositions;
        [ReadOnly] public NativeArray<int> CellStarts;
        [ReadOnly] public NativeArray<float> Corrections;
        [ReadOnly] public NativeArray<float4> BoundaryTerms;
        [ReadOnly] public NativeArray<float> TimeStep;
        public NativeArray<float4> SortedVelocities;
        public NativeArray<float> Kappa;
        public SphMath M;
        public int Solve;

        public void Execute(int i)
        {
            float3 xi = SortedPositions[i].xyz;
            float ci = Corrections[i];
            int3 cell = M.CellOf(xi);

            float3 dv = DfsphDefines.WallPush(ci, BoundaryTerms[i].xyz);
            for (int dz = -1; dz <= 1; dz++)
            for (int dy = -1; dy <= 1; dy++)
            {
                int2 row = M.NeighbourRow(xi, cell, dy, dz, CellStarts);
                for (int j = row.x; j < row.y; j++)
                {
                    float3 d = xi - SortedPositions[j].xyz;
                    float r2 = dot(d, d);
                    if (j == i || r2 >= M.SmoothingRadius2) continue;
                    dv += M.ParticleVolume * (ci + Corrections[j]) * M.SplineGradient(d, sqrt(r2));
                }
            }
            float4 v = SortedVelocities[i];
            if (Solve == DfsphDefines.DivergenceSolve)
            {
                SortedVelocities[i] = float4(v.xyz - dv, v.w);
            }
            else
            {
                SortedVelocities[i] = float4(v.xyz - TimeStep[0] * dv, v.w);
                Kappa[i] += ci;
            }
        }
    }

    /// <summary>
    /// ComputeResidual: the compression rate D rho~_i / Dt = sum_j V v_ij . grad W_ij + (v_i - v_b) . G_b (v_b = 0), the
    /// residual r_i (compression only: a free surface may expand) and the next c_i: r_i F_i for the divergence solve
    /// (Bender &amp; Koschier 2017, alg. 2), and for the density solve (alg. 3) a relaxed correction towards this
    /// substep's target max(1, rho~_i - MaxDecompressionRate dt), of either sign but not below -K_i (projected Jacobi: the
    /// pressure may fall, but never into tension).
    /// </summary>
    [BurstCompile]
    struct ComputeResidualJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<float4> SortedPositions;
        [ReadOnly] public NativeArray<float4> SortedVelocities;
        [ReadOnly] public NativeArray<int> CellStarts;
        [ReadOnly] public NativeArray<float> Densities;
        [ReadOnly] public NativeArray<float> Factors;
        [ReadOnly] public NativeArray<float4> BoundaryTerms;
        [ReadOnly] public NativeArray<float> Kappa;
        [ReadOnly] public NativeArray<float> TimeStep;
        [WriteOnly] public NativeArray<float> Corrections;
        [WriteOnly] public NativeArray<float> Residuals;
        public SphMath M;
        public int Solve;

        public void Execute(int i)
        {
            float3 xi = SortedPositions[i].xyz;
            float3 vi = SortedVelocities[i].xyz;
            int3 cell = M.CellOf(xi);

            float rate = dot(vi, BoundaryTerms[i].xyz) - BoundaryTerms[i].w;
            for (int dz = -1; dz <= 1; dz++)
            for (int dy = -1; dy <= 1; dy++)
            {
                int2 row = M.NeighbourRow(xi, cell, dy, dz, CellStarts);
                for (int j = row.x; j < row.y; j++)
                {
                    float3 d = xi - SortedPositions[j].xyz;
                    float r2 = dot(d, d);
                    if (j == i || r2 >= M.SmoothingRadius2) continue;
                    rate += M.ParticleVolume * dot(vi - SortedVelocities[j].xyz, M.SplineGradient(d, sqrt(r2)));
                }
            }
            float residual;
            if (Solve == DfsphDefines.DivergenceSolve)
            {
                residual = max(rate, 0f);
                Corrections[i] = residual * Factors[i];
            }
            else
            {
                float dt = TimeStep[0];
                float volume = Densities[i] / M.RestDensity;
                float error = volume + dt * rate - max(1f, volume - DfsphDefines.MaxDecompressionRate * dt);
                residual = max(error, 0f);
                Corrections[i] = max(DfsphDefines.Relaxation * error * Factors[i] / (dt * dt), -Kappa[i]);
            }
            Residuals[i] = residual;
        }
    }

    /// <summary>
    /// FinishIteration: the mean residual against the stop criterion (dt times it for the divergence solve, whose c is
    /// dt-free); counts the round about to be applied, or stops at MaxIterations.
    /// </summary>
    [BurstCompile]
    struct FinishIterationJob : IJob
    {
        [ReadOnly] public NativeArray<float> Residuals;
        [ReadOnly] public NativeArray<float> TimeStep;
        public NativeArray<SolveState> SolveStates;
        public DfsphConstants D;
        public int Solve;
        public int ParticleCount;

        public void Execute()
        {
            SolveState state = SolveStates[Solve];
            // The kernels sum in a tree, to a few ulps; a running float sum over 10^5 particles is not that close.
            double sum = 0;
            for (int i = 0; i < ParticleCount; i++)
                sum += Residuals[i];

            bool divergence = Solve == DfsphDefines.DivergenceSolve;
            float error = (float)sum / ParticleCount * (divergence ? TimeStep[0] : 1f);
            uint minimum = divergence ? D.MinDivergenceIterations : D.MinDensityIterations;
            state.Error = error;
            if (error <= (divergence ? D.MaxDivergenceError : D.MaxDensityError) && state.Rounds >= minimum)
                state.Stop = SolveState.Converged;
            else if (state.Rounds >= D.MaxIterations)
                state.Stop = SolveState.AtMaxIterations;
            else
                state.Rounds += 1;
            SolveStates[Solve] = state;
        }
    }

    /// <summary>PredictVelocity: v* = v + dt (f / rho + g), the non-pressure accelerations before the constant-density solve.</summary>
    [BurstCompile]
    struct PredictVelocityJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<float4> Forces;
        [ReadOnly] public NativeArray<float> Densities;
        [ReadOnly] public NativeArray<float> TimeStep;
        public NativeArray<float4> SortedVelocities;
        public SphMath M;

        public void Execute(int i)
        {
            float3 a = Forces[i].xyz / Densities[i] + M.Gravity;
            float4 v = SortedVelocities[i];
            SortedVelocities[i] = float4(v.xyz + TimeStep[0] * a, v.w);
        }
    }

    /// <summary>Viscosity.compute: the viscous force density f_i = rho_i a_visc,i of Morris, Fox &amp; Zhu 1997 (eq. 8).</summary>
    [BurstCompile]
    struct ComputeViscosityJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<float4> SortedPositions;
        [ReadOnly] public NativeArray<float4> SortedVelocities;
        [ReadOnly] public NativeArray<float> Densities;
        [ReadOnly] public NativeArray<int> CellStarts;
        [WriteOnly] public NativeArray<float4> Forces;
        public SphMath M;

        public void Execute(int i)
        {
            float3 xi = SortedPositions[i].xyz;
            float3 vi = SortedVelocities[i].xyz;
            float rhoi = Densities[i];
            int3 cell = M.CellOf(xi);

            float3 a = 0;
            for (int dz = -1; dz <= 1; dz++)
            for (int dy = -1; dy <= 1; dy++)
            {
                int2 row = M.NeighbourRow(xi, cell, dy, dz, CellStarts);
                for (int j = row.x; j < row.y; j++)
                {
                    float3 d = xi - SortedPositions[j].xyz;
                    float r2 = dot(d, d);
                    if (j == i || r2 >= M.SmoothingRadius2) continue;
                    float3 gradient = M.SplineGradient(d, sqrt(r2));
                    a += M.ViscousAcceleration(d, vi - SortedVelocities[j].xyz, r2, gradient, rhoi, Densities[j]);
                }
            }
            Forces[i] = float4(rhoi * a, 0);
        }
    }
}
