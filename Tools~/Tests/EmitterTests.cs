using System;
using System.Collections.Generic;
using System.Linq;
using System.Runtime.InteropServices;
using NUnit.Framework;
using Rill.Sph.Core;
using Rill.Sph.Host.Validation;
using Rill.Sph.Host.Vulkan;
using Vector3 = System.Numerics.Vector3;
using Vector4 = System.Numerics.Vector4;

namespace Rill.Sph.Tests.Host
{
    /// <summary>Emitters and drains: the bookkeeping of a varying particle count, on both devices.</summary>
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class EmitterTests
    {
        readonly string deviceName;

        public EmitterTests(string deviceName) => this.deviceName = deviceName;

        IComputeDevice Device => Devices.Named(deviceName);

        /// <summary>A nozzle pouring into a shallow pool that a drain in the floor empties; small enough to step a few hundred times.</summary>
        public static FluidScene NozzleOverDrain(NeighbourSort sort = NeighbourSort.Counting)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.3f, 0.4f, 0.2f)), Seed = 3 };
            scene.Settings.Sort = sort;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.3f, 0.06f, 0.2f))));
            // 5 points at 1 m/s: at most 250 particles/s.
            scene.Emitters.Add(Emitter.Nozzle(new Vector3(0.1f, 0.3f, 0.1f), -Vector3.UnitY, 0.02f, 1f, 240f, 0.02f, 0.5f));
            scene.Emitters.Add(Emitter.Box(new Vector3(0.22f, 0.3f, 0.1f), new Vector3(0.04f, 0.04f, 0.04f), new Vector3(0, -0.5f, 0), 100f, 0.1f));
            scene.Drains.Add(Drain.Box(new Vector3(0.22f, 0.02f, 0.1f), new Vector3(0.1f, 0.04f, 0.1f)));
            scene.Drains.Add(Drain.Sphere(new Vector3(0.05f, 0.0f, 0.05f), 0.04f));
            scene.Capacity = 2000;
            return scene;
        }

        /// <summary>
        /// Live count = initial + emitted - drained after every step, seen in the particles themselves (new ids are the
        /// emitted, ids gone the drained, none twice, none back) and in the schedules; validate runs it for 10,000 steps.
        /// </summary>
        [TestCase(NeighbourSort.Counting, EmitterCases.SmallAccountingSteps)]
        [TestCase(NeighbourSort.Bitonic, EmitterCases.SmallAccountingSteps / 2)]
        public void TheLiveCountIsInitialPlusEmittedMinusDrained(NeighbourSort sort, int steps)
        {
            EmitterCases.AccountingResult a = EmitterCases.Accounting(Device, steps, sort);
            TestContext.Progress.WriteLine($"{sort}: {a.Steps} steps to {a.SimulatedSeconds:0.000} s: {a.Initial} + {a.Emitted} - {a.Drained} = {a.FinalLive}, live {a.MinLive}..{a.MaxLive}");
            Assert.That(a.FirstMismatch, Is.Null);
            Assert.That(a.Emitted, Is.GreaterThan(50));
            Assert.That(a.Drained, Is.GreaterThan(a.Initial / 4), "the drains should empty part of the pool");
            Assert.That(a.Skipped, Is.Zero);
        }

        /// <summary>
        /// Every particle inside a drain when a substep starts is gone after it, and no other: the first sort sees
        /// the initial positions, so exactly those inside go; later, every one a substep started inside goes.
        /// </summary>
        [Test]
        public void DrainedParticlesAreGone()
        {
            FluidScene scene = NozzleOverDrain();
            scene.Emitters.Clear();
            scene.Capacity = 0;
            bool InADrain(Vector4 p) => scene.Drains.Any(d => d.Contains(new Vector3(p.X, p.Y, p.Z)));
            using var solver = new FluidSolver(Device, scene);
            ParticleState before = solver.ReadState();
            for (int step = 0; step < 20; step++)
            {
                var inside = new HashSet<uint>(Enumerable.Range(0, before.Count).Where(i => InADrain(before.Positions[i])).Select(i => before.Ids[i]));
                long drained = solver.Drained;
                solver.Step();
                ParticleState after = solver.ReadState();
                Assert.That(solver.Drained - drained, Is.EqualTo(inside.Count), $"step {step}");
                Assert.That(after.Ids.Where(inside.Contains), Is.Empty, $"step {step}: particles that were in a drain");
                Assert.That(after.Count, Is.EqualTo(before.Count - inside.Count));
                before = after;
            }
            Assert.That(solver.Drained, Is.GreaterThan(0));
        }

        /// <summary>
        /// The neighbour grid after a drain holds every pair within h of the particles left exactly once, and
        /// no drained particle: the invariant of NeighbourSearchTests, with particles gone. Coordinates are
        /// multiples of 1/256 and the drains' bounds too, so every comparison is exact on any device.
        /// </summary>
        [TestCase(NeighbourSort.Counting)]
        [TestCase(NeighbourSort.Bitonic)]
        public void AfterADrainEveryPairOfTheRestIsVisitedOnce(NeighbourSort sort)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(4f)) };
            scene.Settings.SmoothingRadius = 1f;
            scene.Settings.ParticleSpacing = 0.5f;
            scene.Settings.Gravity = Vector3.Zero;
            scene.Settings.Sort = sort;
            var random = new Random(17);
            float Quantise(double x) => (float)(Math.Round(x * 256) / 256);
            for (int i = 0; i < 1500; i++)
                scene.Particles.Add(new FluidParticle(new Vector3(Quantise(4 * random.NextDouble()), Quantise(4 * random.NextDouble()), Quantise(4 * random.NextDouble()))));
            scene.Drains.Add(Drain.Box(new Vector3(1f, 1f, 2f), new Vector3(1.5f, 2f, 4f)));
            scene.Drains.Add(Drain.Sphere(new Vector3(3f, 3f, 3f), 0.75f));
            var p = scene.Particles.Select(q => q.Position).ToList();
            var left = Enumerable.Range(0, p.Count).Where(i => !scene.Drains.Any(d => d.Contains(p[i]))).ToList();
            Assert.That(left.Count, Is.InRange(500, 1400));

            using var solver = new FluidSolver(Device, scene);
            NeighbourCount[] gpu = solver.CountNeighbours();
            Assert.That(solver.ParticleCount, Is.EqualTo(left.Count));
            var kept = new HashSet<int>(left);
            for (int i = 0; i < p.Count; i++)
            {
                var expected = new NeighbourCount();
                if (kept.Contains(i))
                    foreach (int j in left)
                    {
                        Vector3 d = p[i] - p[j];
                        if (j == i || Vector3.Dot(d, d) >= 1f) continue;
                        expected.WithinRadius++;
                        unchecked
                        {
                            expected.IdSum += (uint)j;
                            expected.IdHashSum += NeighbourCount.HashId((uint)j);
                        }
                    }
                Assert.That((gpu[i].WithinRadius, gpu[i].IdSum, gpu[i].IdHashSum), Is.EqualTo((expected.WithinRadius, expected.IdSum, expected.IdHashSum)),
                    $"particle {i} at {p[i]}" + (kept.Contains(i) ? "" : ", drained"));
            }
        }

        /// <summary>
        /// The mass that crosses a plane a few spacings below a nozzle per second, once the jet is through it, is
        /// rate x particle mass within 2 %: the particles leave at the rate and none goes back.
        /// </summary>
        [TestCase(PressureMethod.Dfsph, 1f)]
        [TestCase(PressureMethod.Muller2003, 0.6f)]
        public void MassFlowThroughANozzleIsTheRate(PressureMethod method, float rateShare)
        {
            EmitterCases.FlowResult f = EmitterCases.NozzleFlow(Device, method, rateShare, 0.15, 0.75);
            TestContext.Progress.WriteLine($"{method}: {f.MeasuredKgPerSecond:0.0000} kg/s through the plane, rate x mass {f.ExpectedKgPerSecond:0.0000} kg/s, {100 * f.RelativeError:+0.00;-0.00} %, {f.Crossed} particles");
            Assert.That(Math.Abs(f.RelativeError), Is.LessThanOrEqualTo(EmitterCases.FlowLimit));
            Assert.That(f.Crossed, Is.GreaterThan(100));
        }

        /// <summary>Both sorts give the same order (the counting sort is stable), so a run with emitters and drains is the same under either.</summary>
        [Test]
        public void BothSortsGiveTheSameRun()
        {
            using var counting = new FluidSolver(Device, NozzleOverDrain(NeighbourSort.Counting));
            using var bitonic = new FluidSolver(Device, NozzleOverDrain(NeighbourSort.Bitonic));
            counting.Step(60);
            bitonic.Step(60);
            Assert.That(counting.Drained, Is.GreaterThan(0));
            Assert.That(bitonic.ParticleCount, Is.EqualTo(counting.ParticleCount));
            Assert.That(bitonic.Drained, Is.EqualTo(counting.Drained));
            ParticleState a = counting.ReadState(), b = bitonic.ReadState();
            Assert.That(b.Ids, Is.EqualTo(a.Ids));
            for (int i = 0; i < a.Count; i++)
                Assert.That((b.Positions[i] - a.Positions[i]).Length(), Is.LessThan(1e-5f), $"particle {a.Ids[i]}");
        }

        [Test]
        public void ParticlesPastTheCapacityAreSkippedAndCounted()
        {
            FluidScene scene = NozzleOverDrain();
            scene.Drains.Clear();
            scene.Drains.Add(Drain.Sphere(new Vector3(0.29f, 0.39f, 0.19f), 0.005f));
            int initial = (int)ParticleLattice.Count(scene);
            scene.Capacity = initial + 30;
            using var solver = new FluidSolver(Device, scene);
            solver.Step(40);
            Assert.That(solver.ParticleCount, Is.EqualTo(scene.Capacity));
            Assert.That(solver.Emitted, Is.EqualTo(30));
            Assert.That(solver.EmissionsSkipped, Is.GreaterThan(0));
            Assert.That(solver.ReadState().Ids.Distinct().Count(), Is.EqualTo(scene.Capacity));
        }

        /// <summary>
        /// Each emitted particle leaves its lattice point at the emitter's velocity from the moment it was due, so
        /// without gravity it is where that motion puts it, on a line through its point, a spacing from the others.
        /// </summary>
        [Test]
        public void EmittedParticlesStartOnTheLatticeWithTheEmitterVelocity()
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.4f, 0.4f, 0.4f)) };
            scene.Settings.Gravity = Vector3.Zero;
            Vector3 direction = Vector3.Normalize(new Vector3(1, 1, 0));
            const float Speed = 0.5f, Rate = 200f;
            var nozzle = Emitter.Nozzle(new Vector3(0.1f, 0.1f, 0.2f), direction, 0.03f, Speed, Rate, 0, 0.1f);
            scene.Emitters.Add(nozzle);
            using var solver = new FluidSolver(Device, scene);
            solver.Step(32);
            ParticleState state = solver.ReadState();
            Assert.That(solver.SimulatedTime, Is.GreaterThan(0.1));
            Assert.That(state.Count, Is.EqualTo(20), "the window's 0.1 s at 200 particles/s: two layers and two more");
            List<Vector3> points = nozzle.Points(scene.Settings.ParticleSpacing);
            Assert.That(points.Count, Is.EqualTo(9));
            float s = scene.Settings.ParticleSpacing;
            for (int i = 0; i < state.Count; i++)
            {
                var x = new Vector3(state.Positions[i].X, state.Positions[i].Y, state.Positions[i].Z);
                uint q = state.Ids[i];
                Vector3 offset = x - points[(int)(q % points.Count)];
                float along = Vector3.Dot(offset, direction);
                double travelled = Speed * (solver.SimulatedTime - (q + 1) / Rate);
                Assert.That((offset - along * direction).Length(), Is.LessThan(0.01f * s), $"particle {q} across the jet");
                Assert.That(along, Is.EqualTo(travelled).Within(0.01 * s), $"particle {q} along the jet");
                Vector3 v = new Vector3(state.Velocities[i].X, state.Velocities[i].Y, state.Velocities[i].Z);
                Assert.That((v - Speed * direction).Length(), Is.LessThan(1e-3f * Speed), $"particle {q}'s velocity");
            }
            for (int i = 0; i < state.Count; i++)
                for (int j = i + 1; j < state.Count; j++)
                    Assert.That((state.Positions[i] - state.Positions[j]).Length(), Is.GreaterThan(0.7f * s), $"particles {state.Ids[i]} and {state.Ids[j]}");
        }

        [Test]
        public void ANewSpacingIsRefusedOnceEmittersAreLaidOut()
        {
            using var solver = new FluidSolver(Device, NozzleOverDrain());
            FluidSettings finer = solver.Settings;
            finer.ParticleSpacing = 0.015f;
            finer.SmoothingRadius = 0.03f;
            var e = Assert.Throws<FluidSettingsException>(() => solver.ApplySettings(finer));
            Assert.That(e.Message, Does.Contain("ParticleSpacing = 0.015").And.Contain("build a new solver"));
            FluidSettings viscous = solver.Settings;
            viscous.Viscosity = 0.05f;
            Assert.DoesNotThrow(() => solver.ApplySettings(viscous));
        }
    }
}
