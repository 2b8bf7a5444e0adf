using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Numerics;
using Rill.Sph.Core;

namespace Rill.Sph.Host.Validation
{
    /// <summary>Emitters and drains (Documentation~/emitters-and-drains.md): the particle bookkeeping and the nozzle's flow.</summary>
    public static class EmitterCases
    {
        /// <summary>Steps of the accounting case: the 10,000 in validate, a few hundred inside ./rill test.</summary>
        public const int FullAccountingSteps = 10000, SmallAccountingSteps = 300;
        public const double FlowLimit = 0.02;

        public sealed class AccountingResult
        {
            public int Initial, Capacity, Steps, MinLive, MaxLive, FinalLive;
            public long Emitted, Drained, Skipped, IdsAppeared, IdsGone;
            public double SimulatedSeconds, WallSeconds;
            /// <summary>The first step where the counts, the ids or the schedule disagreed, and how; null if none did.</summary>
            public string FirstMismatch;
            public FluidDiagnostics Final;
        }

        /// <summary>
        /// A small basin that two nozzles (one endless, one with a window) and a box emitter fill and a floor drain and a
        /// sphere drain empty, so that particles come and go all along.
        /// </summary>
        public static FluidScene AccountingScene(NeighbourSort sort = NeighbourSort.Counting)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.3f, 0.4f, 0.16f)), Seed = 5 };
            scene.Settings.Sort = sort;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.3f, 0.06f, 0.16f))));
            // Nozzles of 5 points at 1 m/s: at most 250 particles/s each.
            scene.Emitters.Add(Emitter.Nozzle(new Vector3(0.08f, 0.32f, 0.08f), -Vector3.UnitY, 0.02f, 1f, 120f));
            scene.Emitters.Add(Emitter.Nozzle(new Vector3(0.2f, 0.3f, 0.08f), new Vector3(0.3f, -1f, 0), 0.02f, 1f, 200f, 0.5f, 8f));
            scene.Emitters.Add(Emitter.Box(new Vector3(0.15f, 0.34f, 0.08f), new Vector3(0.04f, 0.04f, 0.04f), new Vector3(0, -0.8f, 0), 150f, 2f, 20f));
            scene.Drains.Add(Drain.Box(new Vector3(0.25f, 0.015f, 0.08f), new Vector3(0.06f, 0.03f, 0.06f)));
            scene.Drains.Add(Drain.Sphere(new Vector3(0.03f, 0.03f, 0.03f), 0.03f));
            scene.Capacity = 1200;
            return scene;
        }

        /// <summary>
        /// After every step: live count = initial + emitted - drained; the ids read back are unique, every new one is an
        /// emitted particle and every one gone a drained one that never returns; and what was emitted is what the
        /// schedules say is due by the last emission's time, less what found the capacity full.
        /// </summary>
        public static AccountingResult Accounting(IComputeDevice device, int steps, NeighbourSort sort = NeighbourSort.Counting)
        {
            FluidScene scene = AccountingScene(sort);
            using var solver = Runner.Open(device, scene);
            var result = new AccountingResult { Initial = solver.ParticleCount, Capacity = solver.Capacity, Steps = steps, MinLive = int.MaxValue };
            var alive = new HashSet<uint>(Enumerable.Range(0, solver.ParticleCount).Select(i => (uint)i));
            var gone = new HashSet<uint>();
            var wall = Stopwatch.StartNew();
            for (int step = 1; step <= steps && result.FirstMismatch == null; step++)
            {
                double emittedAt = solver.SimulatedTime;
                solver.Step();
                ParticleState state = solver.ReadState();
                var now = new HashSet<uint>(state.Ids);
                result.IdsAppeared += now.Count(id => !alive.Contains(id));
                foreach (uint id in alive)
                    if (!now.Contains(id))
                    {
                        gone.Add(id);
                        result.IdsGone++;
                    }
                alive = now;
                long due = scene.Emitters.Sum(e => e.DueBy(emittedAt));
                int live = solver.ParticleCount;
                result.MinLive = Math.Min(result.MinLive, live);
                result.MaxLive = Math.Max(result.MaxLive, live);

                string Mismatch(string what) => $"step {step}: {what}";
                if (live != result.Initial + solver.Emitted - solver.Drained)
                    result.FirstMismatch = Mismatch($"live {live} != {result.Initial} + {solver.Emitted} - {solver.Drained}");
                else if (state.Count != live || now.Count != live)
                    result.FirstMismatch = Mismatch($"{state.Count} particles read back, {now.Count} distinct ids, live {live}");
                else if (now.Overlaps(gone))
                    result.FirstMismatch = Mismatch("a drained particle came back");
                else if (result.IdsAppeared != solver.Emitted || result.IdsGone != solver.Drained)
                    result.FirstMismatch = Mismatch($"{result.IdsAppeared} new ids for {solver.Emitted} emitted, {result.IdsGone} ids gone for {solver.Drained} drained");
                else if (solver.Emitted + solver.EmissionsSkipped != due)
                    result.FirstMismatch = Mismatch($"{solver.Emitted} emitted + {solver.EmissionsSkipped} skipped != {due} due by t = {emittedAt:0.######} s");
                result.Final = FluidDiagnostics.Measure(state, solver.Settings, solver.Container);
                if (result.Final.NanCount > 0 && result.FirstMismatch == null)
                    result.FirstMismatch = Mismatch($"{result.Final.NanCount} NaN particles");
            }
            result.WallSeconds = wall.Elapsed.TotalSeconds;
            result.SimulatedSeconds = solver.SimulatedTime;
            result.FinalLive = solver.ParticleCount;
            result.Emitted = solver.Emitted;
            result.Drained = solver.Drained;
            result.Skipped = solver.EmissionsSkipped;
            return result;
        }

        public sealed class FlowResult
        {
            public PressureMethod Method;
            public double Rate, MeasuredKgPerSecond, ExpectedKgPerSecond, From, To;
            public long Crossed;
            public double RelativeError => MeasuredKgPerSecond / ExpectedKgPerSecond - 1;
        }

        /// <summary>
        /// The mass that crosses a plane 3 spacings below a downward nozzle between two times, per second, against
        /// rate x particle mass: the particles leave at the rate, and none goes back up through the plane.
        /// rateShare is the share of the nozzle's most (all its points every spacing / speed).
        /// </summary>
        public static FlowResult NozzleFlow(IComputeDevice device, PressureMethod method, float rateShare, double from, double to)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.3f, 0.6f, 0.3f)) };
            scene.Settings.Method = method;
            if (method == PressureMethod.Muller2003)
            {
                scene.Settings.AdaptiveTimeStep = false;
                scene.Settings.TimeStep = 1e-3f;
            }
            float s = scene.Settings.ParticleSpacing;
            const float Radius = 0.03f, Speed = 1.5f;
            var nozzle = new Vector3(0.15f, 0.5f, 0.15f);
            int points = Emitter.Nozzle(nozzle, -Vector3.UnitY, Radius, Speed, 1f).Points(s).Count;
            float rate = (float)(rateShare * Emitter.MaxNozzleRate(points, Speed, s));
            scene.Emitters.Add(Emitter.Nozzle(nozzle, -Vector3.UnitY, Radius, Speed, rate));
            scene.Drains.Add(Drain.Box(new Vector3(0.15f, 0.05f, 0.15f), new Vector3(0.3f, 0.1f, 0.3f)));
            scene.Capacity = 4000;
            float plane = nozzle.Y - 3 * s;

            using var solver = Runner.Open(device, scene);
            // Crossed: every particle emitted that has been below the plane at some look, so one that bobs back up still
            // counts once; the drained ones were below.
            var below = new HashSet<uint>();
            long Crossed()
            {
                ParticleState state = solver.ReadState();
                var above = new HashSet<uint>();
                for (int i = 0; i < state.Count; i++)
                    if (state.Positions[i].Y >= plane) above.Add(state.Ids[i]);
                    else below.Add(state.Ids[i]);
                return solver.Emitted - above.Count(id => !below.Contains(id));
            }
            while (solver.SimulatedTime < from)
            {
                solver.Step(5);
                Crossed();
            }
            // The particles of one row of the nozzle cross together, a row every spacing / speed, so a count between two
            // times is off by up to a row (4 % of this window): the rate is the least-squares slope of the count over time.
            var times = new List<double>();
            var counts = new List<double>();
            for (double t = solver.SimulatedTime; t < to; t = solver.SimulatedTime)
            {
                times.Add(t);
                counts.Add(Crossed());
                solver.Step(5);
            }
            double mt = times.Average(), mc = counts.Average();
            double slope = times.Zip(counts, (t, c) => (t - mt) * (c - mc)).Sum() / times.Sum(t => (t - mt) * (t - mt));
            double mass = scene.Settings.ParticleMass;
            return new FlowResult
            {
                Method = method, Rate = rate, From = times[0], To = times[times.Count - 1], Crossed = (long)(counts[counts.Count - 1] - counts[0]),
                MeasuredKgPerSecond = slope * mass, ExpectedKgPerSecond = rate * mass,
            };
        }

        public static IEnumerable<CaseResult> Rows(IComputeDevice device, CaseSize size)
        {
            int steps = size == CaseSize.Full ? FullAccountingSteps : SmallAccountingSteps;
            foreach (NeighbourSort sort in new[] { NeighbourSort.Counting, NeighbourSort.Bitonic })
            {
                AccountingResult a = Accounting(device, sort == NeighbourSort.Counting ? steps : steps / 10, sort);
                yield return new CaseResult($"emitters: live = initial + emitted - drained, {a.Steps} steps ({sort.ToString().ToLowerInvariant()})",
                    a.FirstMismatch ?? $"exact: {a.Initial} + {a.Emitted} - {a.Drained} = {a.FinalLive}, live {a.MinLive}..{a.MaxLive}",
                    "exact at every step, ids unique", a.FirstMismatch == null && a.Emitted > 0 && a.Drained > 0)
                {
                    Data =
                    {
                        ["initial"] = a.Initial, ["capacity"] = a.Capacity, ["steps"] = a.Steps, ["emitted"] = a.Emitted, ["drained"] = a.Drained,
                        ["skipped"] = a.Skipped, ["minLive"] = a.MinLive, ["maxLive"] = a.MaxLive, ["finalLive"] = a.FinalLive,
                        ["simulatedSeconds"] = a.SimulatedSeconds, ["wallSeconds"] = a.WallSeconds, ["mismatch"] = a.FirstMismatch,
                    },
                };
            }
            foreach (var (method, share) in new[] { (PressureMethod.Dfsph, 1f), (PressureMethod.Muller2003, 0.6f) })
            {
                FlowResult f = NozzleFlow(device, method, share, 0.15, size == CaseSize.Full ? 1.15 : 0.75);
                yield return new CaseResult($"emitters: nozzle mass flow ({method}, {f.Rate:0} particles/s)",
                    $"{f.MeasuredKgPerSecond:0.0000} kg/s vs {f.ExpectedKgPerSecond:0.0000} ({100 * f.RelativeError:+0.00;-0.00}%)",
                    $"within {100 * FlowLimit}%", Math.Abs(f.RelativeError) <= FlowLimit)
                {
                    Data =
                    {
                        ["method"] = method.ToString(), ["rate"] = f.Rate, ["measured"] = f.MeasuredKgPerSecond, ["expected"] = f.ExpectedKgPerSecond,
                        ["from"] = f.From, ["to"] = f.To, ["crossed"] = f.Crossed,
                    },
                };
            }
        }
    }
}
