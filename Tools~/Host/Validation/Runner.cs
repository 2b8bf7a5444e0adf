using System;
using System.Diagnostics;
using System.Runtime.CompilerServices;
using Rill.Sph.Core;
using Rill.Sph.Host.Cli;

namespace Rill.Sph.Host.Validation
{
    /// <summary>Steps a solver and looks at its state every so often.</summary>
    public static class Runner
    {
        /// <summary>
        /// Runs until the simulated time reaches duration, calling look every interval simulated seconds
        /// (and at the start and the end) with the state; stops early when look returns false, or with a last look
        /// when the substeps exceed StepBudget times those of the fixed step (an adaptive clock that stalls, its steps
        /// shrunk by runaway speeds, would otherwise never end: the caller sees SimulatedTime short of duration).
        /// Returns the wall seconds spent stepping.
        /// </summary>
        public static double Run(IComputeDevice device, FluidSolver solver, double duration, double interval,
            Func<double, ParticleState, bool> look)
        {
            var wall = new Stopwatch();
            double next = 0;
            FluidSettings settings = solver.Settings;
            int chunk = settings.AdaptiveTimeStep ? 10 : Math.Max(1, (int)Math.Floor(interval / settings.TimeStep));
            long budget = solver.StepCount + StepBudget * (long)Math.Ceiling(duration / settings.TimeStep);
            while (true)
            {
                double time = solver.SimulatedTime;
                if (solver.StepCount >= budget)
                {
                    look(time, solver.ReadState());
                    break;
                }
                if (time >= next - 1e-9 || time >= duration - 1e-9)
                {
                    if (!look(time, solver.ReadState()) || time >= duration - 1e-9) break;
                    next += interval;
                }
                int steps = settings.AdaptiveTimeStep ? chunk : (int)Math.Max(1, Math.Min(chunk, Math.Ceiling((Math.Min(next, duration) - time) / settings.TimeStep - 1e-6)));
                wall.Start();
                solver.Step(steps);
                Commands.Wait(device);
                wall.Stop();
            }
            return wall.Elapsed.TotalSeconds;
        }

        /// <summary>
        /// The solver of every validate case; with validate --compare-devices (Agreement set), the scene's first substep is first
        /// run on this device and on the CPU device, and the two results compared (DeviceAgreement).
        /// </summary>
        public static FluidSolver Open(IComputeDevice device, FluidScene scene, [CallerMemberName] string caseName = "")
        {
            Agreement?.Compare(device, scene, caseName);
            return new FluidSolver(device, scene);
        }

        /// <summary>Set by validate --compare-devices.</summary>
        public static DeviceAgreement Agreement;

        /// <summary>The most substeps a run may take, in substeps of the fixed step over the same duration.</summary>
        public const int StepBudget = 1000;

        public static bool Healthy(FluidDiagnostics d) => d.NanCount == 0 && d.OutsideCount == 0;
    }
}
