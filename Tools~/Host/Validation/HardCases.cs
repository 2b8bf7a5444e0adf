using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using Rill.Sph.Core;

namespace Rill.Sph.Host.Validation
{
    /// <summary>
    /// Scenes that break naive solvers. Each must finish with no NaN and no particle outside the
    /// container, or be refused with an error naming the parameter. Each runs twice: with a fixed
    /// time step and with the adaptive one, to show what the CFL guard rescues.
    /// </summary>
    public static class HardCases
    {
        public sealed class Outcome
        {
            public string Case;
            public bool Adaptive;
            public string Rejected;
            public FluidDiagnostics Final;
            public double MaxSpeedSeen, SpeedScale, WallSeconds;
            public int Steps;

            /// <summary>The simulated time reached when the run ended: short of the duration when its clock stalled.</summary>
            public double SimulatedTime, Duration;

            public bool Finished => Rejected == null;
            // Run stops early on a NaN (its look) or at Runner.StepBudget: short of the duration without a NaN, the clock stalled.
            public bool Stalled => Finished && Final.NanCount == 0 && SimulatedTime < Duration - 1e-9;
            public bool Healthy => Rejected != null || (Final.NanCount == 0 && Final.OutsideCount == 0);
            /// <summary>Finished, and no particle ever went faster than ten times the speeds the scene can explain.</summary>
            public bool Calm => Finished && !Stalled && Healthy && MaxSpeedSeen <= 10 * SpeedScale;

            public string Summary => Rejected != null ? "refused: " + Rejected.Split('\n').Last().Trim()
                : $"max speed {MaxSpeedSeen:0.##} m/s, NaN {Final.NanCount}, outside {Final.OutsideCount}, {Steps} steps" +
                  (Stalled ? $", stalled at {SimulatedTime:0.####} of {Duration} s" : "");
        }

        static readonly Box Tank = new Box(Vector3.Zero, new Vector3(0.3f, 0.3f, 0.3f));

        // The hard cases are the seed's method's (Seed2003); the Dfsph rows of `validate` convert them.
        static FluidScene InTank() => new FluidScene { Settings = FluidSettings.Seed2003(), Container = Tank };

        static FluidScene Block(Box block, Vector3 velocity = default)
        {
            FluidScene scene = InTank();
            scene.Blocks.Add(new FluidBlock(block, velocity));
            return scene;
        }

        static Box Cube(float min, float max) => new Box(new Vector3(min), new Vector3(max));

        /// <summary>(name, scene, seconds to run, the speed the scene can explain: free fall, initial motion, sound).</summary>
        public static IEnumerable<(string name, FluidScene scene, double duration, double speedScale)> All()
        {
            double fall = Math.Sqrt(2 * 9.81 * 0.3);

            var stiff = Block(new Box(Vector3.Zero, new Vector3(0.12f, 0.12f, 0.12f)));
            stiff.Settings.Stiffness = 1e6f;
            yield return ("very high stiffness (k = 1e6)", stiff, 0.02, fall);

            var atLimit = Block(new Box(Vector3.Zero, new Vector3(0.12f, 0.12f, 0.12f)));
            atLimit.Settings.TimeStep = (float)(0.999 * atLimit.Settings.StableTimeStep);
            yield return ("time step at the stability limit", atLimit, 0.3, fall);

            var aboveLimit = Block(new Box(Vector3.Zero, new Vector3(0.12f, 0.12f, 0.12f)));
            aboveLimit.Settings.TimeStep = (float)(1.5 * aboveLimit.Settings.StableTimeStep);
            yield return ("time step 1.5x the stability limit", aboveLimit, 0.3, fall);

            var compressed = InTank();
            FluidScene lattice = InTank();
            lattice.Jitter = 0.05f;
            lattice.Settings.ParticleSpacing = 0.5f * compressed.Settings.ParticleSpacing;
            lattice.Settings.SmoothingRadius = 0.5f * compressed.Settings.SmoothingRadius;
            lattice.Blocks.Add(new FluidBlock(Cube(0.1f, 0.2f)));
            compressed.Particles.AddRange(ParticleLattice.Fill(lattice));
            yield return ("block at half its rest spacing", compressed, 0.1, Math.Sqrt(7 * compressed.Settings.Stiffness) + fall);

            var coincident = InTank();
            foreach (FluidParticle p in ParticleLattice.Fill(Block(Cube(0.1f, 0.2f))))
                for (int copy = 0; copy < 3; copy++)
                    coincident.Particles.Add(p);
            yield return ("coincident particles (3 per site)", coincident, 0.1, Math.Sqrt(2 * coincident.Settings.Stiffness) + fall);

            FluidScene oneCell = InTank();
            oneCell.Seed = 4;
            var random = new Random(4);
            var grid = new CellGrid(Tank, oneCell.Settings.SmoothingRadius);
            for (int i = 0; i < 400; i++)
                oneCell.Particles.Add(new FluidParticle(new Vector3(0.15f, 0.15f, 0.15f) +
                    new Vector3((float)random.NextDouble() * grid.CellWidth, (float)random.NextDouble() * grid.CellSize, (float)random.NextDouble() * grid.CellSize) * 0.99f));
            yield return ("400 particles in one cell", oneCell, 0.1, Math.Sqrt(400 * oneCell.Settings.Stiffness) + fall);

            var jet = Block(new Box(new Vector3(0.1f, 0.1f, 0.12f), new Vector3(0.2f, 0.16f, 0.18f)), new Vector3(20, 0, 0));
            yield return ("jet at 20 m/s into a wall", jet, 0.05, 20 + fall);

            var full = Block(new Box(Vector3.Zero, new Vector3(0.3f, 0.1f, 0.3f)));
            full.Jitter = 0;
            yield return ("block at rest touching the walls", full, 0.3, fall);

            var single = InTank();
            single.Particles.Add(new FluidParticle(new Vector3(0.15f, 0.2f, 0.15f), new Vector3(1, 0, 0)));
            yield return ("a single particle", single, 0.5, fall + 1);

            var pair = InTank();
            pair.Particles.Add(new FluidParticle(new Vector3(0.15f, 0.2f, 0.15f)));
            pair.Particles.Add(new FluidParticle(new Vector3(0.16f, 0.2f, 0.15f)));
            yield return ("two particles", pair, 0.5, fall + Math.Sqrt(pair.Settings.Stiffness));

            var weightless = Block(Cube(0.1f, 0.2f));
            weightless.Settings.Gravity = Vector3.Zero;
            yield return ("zero gravity", weightless, 0.3, 1);
        }

        public static Outcome Run(IComputeDevice device, string name, FluidScene scene, double duration, double speedScale, bool adaptive)
        {
            scene.Settings.AdaptiveTimeStep = adaptive;
            var outcome = new Outcome { Case = name, Adaptive = adaptive, SpeedScale = speedScale, Duration = duration };
            var problems = scene.Validate();
            if (problems.Count > 0)
            {
                outcome.Rejected = string.Join("; ", problems);
                return outcome;
            }
            using var solver = Runner.Open(device, scene, "hard: " + name);
            ParticleState last = null;
            outcome.WallSeconds = Runner.Run(device, solver, duration, duration / 20, (t, state) =>
            {
                last = state;
                FluidDiagnostics d = FluidDiagnostics.Measure(state, scene.Settings, scene.Container);
                outcome.MaxSpeedSeen = Math.Max(outcome.MaxSpeedSeen, d.NanCount > 0 ? double.PositiveInfinity : d.MaxSpeed);
                return d.NanCount == 0;
            });
            outcome.Final = FluidDiagnostics.Measure(last, scene.Settings, scene.Container);
            outcome.Steps = (int)solver.StepCount;
            outcome.SimulatedTime = solver.SimulatedTime;
            return outcome;
        }
    }
}
