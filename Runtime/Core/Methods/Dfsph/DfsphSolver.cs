using System;
using System.Runtime.InteropServices;

namespace Rill.Sph.Core
{
    /// <summary>
    /// Bender &amp; Koschier 2017 (Shaders/Methods/Dfsph/Dfsph.compute and Documentation~/methods.md):
    /// density and factor, the divergence-free solve, the non-pressure forces (NonPressureForces), the clock
    /// (CFL on velocity, the walls' limit, the force condition with the last solve's accelerations), the predicted
    /// velocity, the constant-density solve and its accelerations (MeasurePressureAcceleration), the
    /// velocity-level contact, then the particles move. Each solve is Begin (a pass that gates the warm
    /// start), the warm start's Apply, then rounds of (Apply, Residual, Finish) after a first Residual and Finish.
    ///
    /// Convergence is decided on the GPU: each round is an indirect dispatch whose groups the Finish kernel
    /// zeroes once the solve stops. In a frame (FluidSolver.Advance) the CPU records a planned number of rounds
    /// per solve, the most the last reported frame needed plus one, and reads nothing back; a solve that needs
    /// more than planned stops there (counted, and planned for in the next frames). Step, the synchronous
    /// diagnostic, reads the solve state back instead and records rounds until the solve has stopped.
    /// </summary>
    public sealed class DfsphSolver : PressureSolver
    {
        const int DivergenceSolve = 0, DensitySolve = 1;
        const int InitialRounds = 16;

        readonly IComputeShader shader;
        readonly int factorKernel, predictKernel, measureKernel;
        readonly int[] beginKernels, applyKernels, residualKernels, finishKernels;
        readonly IComputeBuffer constants, factors, divergenceFactors, fluidDensities, boundaryTerms, corrections, divergencePressures, predictedVelocities,
            residualSums, solveStates, solveStats;
        readonly int[] roundSlots = new int[2];
        // Step: the rounds recorded before the first readback, last substep's plus one. A frame: the rounds recorded.
        readonly int[] stepRounds = { 1, 2 };
        readonly int[] frameRounds = new int[2];
        readonly uint[] states = new uint[8];
        readonly uint[] noStatistics = new uint[8];

        public DfsphSolver(SubstepContext context, FluidSettings settings) : base(context)
        {
            shader = context.Device.LoadShader("Dfsph");
            factorKernel = shader.FindKernel("ComputeDensityAndFactor");
            predictKernel = shader.FindKernel("PredictVelocity");
            measureKernel = shader.FindKernel("MeasurePressureAcceleration");
            beginKernels = new[] { shader.FindKernel("BeginDivergenceSolve"), shader.FindKernel("BeginDensitySolve") };
            applyKernels = new[] { shader.FindKernel("ApplyDivergencePressure"), shader.FindKernel("ApplyDensityPressure") };
            residualKernels = new[] { shader.FindKernel("ComputeDivergenceResidual"), shader.FindKernel("ComputeDensityResidual") };
            finishKernels = new[] { shader.FindKernel("FinishDivergenceIteration"), shader.FindKernel("FinishDensityIteration") };
            for (int solve = 0; solve < 2; solve++)
            {
                string name = solve == DivergenceSolve ? "divergence" : "density";
                roundSlots[solve] = context.Frame.AddSlot(name + " rounds", FrameSchedule.Rule.Owned, 0, groupSize: shader.GetThreadGroupSizeX(applyKernels[solve]));
                // Finish's groups sit in the slot after (SetRounds in the shader).
                if (context.Frame.AddSlot(name + " finish", FrameSchedule.Rule.Owned, 0) != roundSlots[solve] + 1)
                    throw new InvalidOperationException("a solve's Finish slot must follow its round slot");
            }

            int n = context.Capacity;
            constants = context.Create(ComputeBufferKind.Constant, 1, Marshal.SizeOf<DfsphConstants>());
            factors = context.Create(ComputeBufferKind.Structured, n, sizeof(float));
            divergenceFactors = context.Create(ComputeBufferKind.Structured, n, sizeof(float));
            fluidDensities = context.Create(ComputeBufferKind.Structured, n, sizeof(float));
            context.FluidDensities = fluidDensities;
            boundaryTerms = context.Create(ComputeBufferKind.Structured, n, 16);
            corrections = context.Create(ComputeBufferKind.Structured, n, sizeof(float));
            divergencePressures = context.Create(ComputeBufferKind.Structured, n, sizeof(float));
            predictedVelocities = context.Create(ComputeBufferKind.Structured, n, 16);
            residualSums = context.Create(ComputeBufferKind.Structured, SubstepContext.GroupsFor(n, shader, residualKernels[0]), sizeof(float));
            solveStates = context.Create(ComputeBufferKind.Structured, 2, 16);
            solveStats = context.Create(ComputeBufferKind.Structured, 2, 16);
            ApplySettings(settings);
        }

        /// <summary>Per solve, since the last ClearFrameStatistics: (rounds, most rounds, solves at MaxIterations, solves out of planned rounds).</summary>
        public override IComputeBuffer FrameStatistics => solveStats;

        public override void ClearFrameStatistics() => solveStats.SetData(noStatistics);

        public override SolverIterations LastIterations
        {
            get
            {
                solveStates.GetData(states);
                return new SolverIterations
                {
                    Divergence = (int)states[0], DivergenceError = BitConverter.Int32BitsToSingle((int)states[2]),
                    Density = (int)states[4], DensityError = BitConverter.Int32BitsToSingle((int)states[6]),
                    HitLimit = states[1] == 2 || states[5] == 2,
                };
            }
        }

        public override void Plan(FrameReport latest, FluidSettings settings)
        {
            int limit = settings.Dfsph.MaxIterations;
            for (int solve = 0; solve < 2; solve++)
            {
                if (latest == null || latest.Substeps == 0)
                {
                    frameRounds[solve] = Math.Min(InitialRounds, limit);
                    continue;
                }
                SolveReport r = solve == DivergenceSolve ? latest.Divergence : latest.Density;
                int minimum = solve == DivergenceSolve ? settings.Dfsph.MinDivergenceIterations : settings.Dfsph.MinDensityIterations;
                double mean = (double)r.Rounds / latest.Substeps;
                int plan = Math.Max((int)Math.Ceiling(mean) + 1, minimum + 1);
                if (r.OutOfRounds * 20 > latest.Substeps)
                    plan = Math.Max(plan, frameRounds[solve] + (frameRounds[solve] + 1) / 2);
                frameRounds[solve] = Math.Min(plan, limit);
            }
        }

        /// <summary>Rounds recorded per solve in the frame being recorded.</summary>
        public override (int divergence, int density) PlannedRounds => (frameRounds[DivergenceSolve], frameRounds[DensitySolve]);

        public override void ApplySettings(FluidSettings settings)
        {
            constants.SetData(new[] { DfsphConstants.Create(settings) });
            // Without the divergence-free solve, what it applied last would keep acting through the colliders' impulses.
            if (!settings.Dfsph.DivergenceSolve)
                divergencePressures.SetData(new float[divergencePressures.Count]);
        }

        public override void Bind()
        {
            ParticleBuffers p = Context.Particles;
            shader.SetConstantBuffer("DfsphConstants", constants);
            // Loose constants every kernel of the file carries; Solve sets them for its own.
            shader.SetInt("RoundSlot", roundSlots[0]);
            shader.SetInt("PlannedRounds", 0);
            int[] kernels = { factorKernel, predictKernel, measureKernel, beginKernels[0], beginKernels[1], applyKernels[0], applyKernels[1],
                residualKernels[0], residualKernels[1], finishKernels[0], finishKernels[1] };
            foreach (int kernel in kernels)
            {
                Context.BindNeighbourPass(shader, kernel);
                Context.BindColliders(shader, kernel);
                shader.SetBuffer(kernel, "SortedVelocities", p.SortedVelocities);
                shader.SetBuffer(kernel, "Densities", Context.Densities);
                shader.SetBuffer(kernel, "Factors", factors);
                shader.SetBuffer(kernel, "DivergenceFactors", divergenceFactors);
                shader.SetBuffer(kernel, "FluidDensities", fluidDensities);
                shader.SetBuffer(kernel, "BoundaryTerms", boundaryTerms);
                shader.SetBuffer(kernel, "Corrections", corrections);
                shader.SetBuffer(kernel, "DivergencePressures", divergencePressures);
                shader.SetBuffer(kernel, "ResidualSums", residualSums);
                shader.SetBuffer(kernel, "SolveStates", solveStates);
                shader.SetBuffer(kernel, "SolveStats", solveStats);
                shader.SetBuffer(kernel, "DispatchArguments", Context.Frame.Arguments);
                shader.SetBuffer(kernel, "Forces", Context.Forces);
                shader.SetBuffer(kernel, "StepClock", Context.Frame.Clock);
                shader.SetBuffer(kernel, "PredictedVelocities", predictedVelocities);
                shader.SetBuffer(kernel, "PressureAccelerationPeak", Context.Clock.PressureAccelerationPeak);
            }
        }

        public override void Substep(FluidSettings settings, bool synchronous)
        {
            DfsphSettings dfsph = settings.Dfsph;
            Context.Dispatch(shader, factorKernel);
            if (dfsph.DivergenceSolve)
                Solve(DivergenceSolve, dfsph, synchronous);
            Context.NonPressureForces.Record();
            Context.Clock.Choose(settings.AdaptiveTimeStep);
            Context.Dispatch(shader, predictKernel);
            Solve(DensitySolve, dfsph, synchronous);
            Context.Dispatch(shader, measureKernel);
            // The contact in Advect writes the impulses that Accumulate reads; the colliders move after both.
            Context.Integrator.AdvectParticles();
            Context.ColliderImpulses?.Accumulate(divergencePressures, Context.ColliderCount);
            Context.Integrator.MoveCollidersClocked();
        }

        void Solve(int solve, DfsphSettings dfsph, bool synchronous)
        {
            shader.SetInt("RoundSlot", roundSlots[solve]);
            shader.SetInt("PlannedRounds", synchronous ? dfsph.MaxIterations : frameRounds[solve]);
            Context.Dispatch(shader, beginKernels[solve]);
            if ((solve == DensitySolve ? dfsph.WarmStart : dfsph.DivergenceWarmStart) > 0)
                Round(applyKernels[solve], solve);
            Round(residualKernels[solve], solve);
            Round(finishKernels[solve], solve, finish: true);

            if (!synchronous)
            {
                for (int r = 0; r < frameRounds[solve]; r++)
                    RecordRound(solve);
                return;
            }
            // The synchronous diagnostic: as many rounds as last time and one more, then in chunks until the GPU says stop.
            int dispatched = 0;
            for (int chunk = Math.Max(stepRounds[solve], 1); ; chunk = Math.Max(chunk, 4))
            {
                for (int r = 0; r < chunk && dispatched < dfsph.MaxIterations; r++, dispatched++)
                    RecordRound(solve);
                solveStates.GetData(states);
                uint rounds = states[4 * solve], stop = states[4 * solve + 1];
                if (stop != 0 || dispatched >= dfsph.MaxIterations)
                {
                    stepRounds[solve] = (int)rounds + 1;
                    return;
                }
            }
        }

        void RecordRound(int solve)
        {
            Round(applyKernels[solve], solve);
            Round(residualKernels[solve], solve);
            Round(finishKernels[solve], solve, finish: true);
        }

        // A kernel of the solve's rounds, in their slot (Finish's is the next).
        void Round(int kernel, int solve, bool finish = false) =>
            Context.Frame.Dispatch(shader, kernel, roundSlots[solve] + (finish ? 1 : 0));

        public override void ReadPressures(ParticleState slots, FluidSettings settings)
        {
            // K is the density solve's pressure over rho^2 / rho0, carried in Positions.w.
            for (int i = 0; i < slots.Count; i++)
                slots.Pressures[i] = slots.Positions[i].W * slots.Densities[i] * slots.Densities[i] / settings.RestDensity;
        }
    }
}
