using System;
using System.Linq;
using NUnit.Framework;
using Rill.Sph.Core;
using Vector3 = System.Numerics.Vector3;

namespace Rill.Sph.Tests
{
    /// <summary>
    /// FluidSolver on the CPU device (BurstComputeDevice, what the Burst backend runs) against the double-precision
    /// references; runs wherever Unity runs, -nographics included.
    /// </summary>
    public class BurstSolverTests
    {
        BurstComputeDevice device;

        [SetUp]
        public void OpenTheDevice() => device = new BurstComputeDevice();

        [TearDown]
        public void CloseTheDevice() => device.Dispose();

        [Test]
        public void OneStepMatchesTheReference()
        {
            FluidScene scene = TestScenes.SettlingBlock();
            using var solver = new FluidSolver(device, scene);
            var reference = new ReferenceSolver(scene);
            solver.Step();
            reference.Step();
            TestScenes.AssertOneStepMatches(solver.ReadState(), reference);
        }

        [Test]
        public void HundredStepsStayWithinAHundredthOfH()
        {
            FluidScene scene = TestScenes.SettlingBlock();
            using var solver = new FluidSolver(device, scene);
            var reference = new ReferenceSolver(scene);
            solver.Step(100);
            reference.Step(100);
            TestScenes.AssertPositionsMatch(solver.ReadState(), reference, 0.01 * scene.Settings.SmoothingRadius);
        }

        [Test]
        public void TheAdaptiveStepNeverExceedsTheLimitAndAdvancesTheClock()
        {
            FluidScene scene = TestScenes.SettlingBlock();
            scene.Settings.AdaptiveTimeStep = true;
            using var solver = new FluidSolver(device, scene);
            solver.Step(10);
            Assert.That(solver.SimulatedTime, Is.GreaterThan(0).And.LessThanOrEqualTo(10 * scene.Settings.TimeStep * (1 + 1e-6)));
        }

        [Test]
        public void AFixedStepAdvancesTheClockByExactlyTheSubsteps()
        {
            FluidScene scene = TestScenes.SettlingBlock();
            using var solver = new FluidSolver(device, scene);
            solver.Step(3);
            solver.Step(4);
            Assert.That(solver.StepCount, Is.EqualTo(7));
            Assert.That(solver.SimulatedTime, Is.EqualTo(7.0 * scene.Settings.TimeStep).Within(1e-6 * scene.Settings.TimeStep));
        }

        [Test]
        public void ABlockSettlesWithNoNaNAndNoneOutside()
        {
            FluidScene scene = TestScenes.SettlingBlock();
            using var solver = new FluidSolver(device, scene);
            solver.Step(500);
            FluidDiagnostics d = FluidDiagnostics.Measure(solver.ReadState(), scene.Settings, scene.Container);
            Assert.That(d.NanCount, Is.Zero);
            Assert.That(d.OutsideCount, Is.Zero);
        }

        [Test]
        public void ItsBuffersAreGoneAfterDispose()
        {
            var solver = new FluidSolver(device, TestScenes.SettlingBlock());
            IComputeBuffer positions = solver.Positions;
            var read = new System.Numerics.Vector4[positions.Count];
            positions.GetData(read);
            Assert.That(read.Any(p => p.Y > 0), "the block's particles were in the buffer");
            solver.Dispose();
            Assert.Throws<ObjectDisposedException>(() => positions.GetData(read), "a buffer taken before Dispose");
            Assert.Throws<ObjectDisposedException>(() => solver.Step(), "the solver itself");
        }

        // MethodsVsReferenceTests' block: against the floor and two walls, moving, so that every wall term, the
        // free surface and viscosity take part.
        static FluidScene Block(PressureMethod method)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.16f, 0.2f, 0.12f)), Jitter = 0.1f, Seed = 5, Settings = FluidSettings.Water() };
            scene.Settings.Method = method;
            scene.Settings.ParticleSpacing = 0.02f;
            scene.Settings.SmoothingRadius = 0.04f;
            scene.Settings.Viscosity = 0.5f;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.12f, 0.12f, 0.12f)), new Vector3(0.3f, 0, 0)));
            return scene;
        }

        [Test]
        public void DfsphMatchesTheReferenceOverTwoSteps()
        {
            FluidScene scene = Block(PressureMethod.Dfsph);
            using var solver = new FluidSolver(device, scene);
            var reference = new DfsphReference(scene);
            for (int step = 0; step < 2; step++)
            {
                solver.Step();
                reference.Step();
                SolverIterations it = solver.LastIterations;
                Assert.That(it.Density, Is.EqualTo(reference.DensityIterations), $"density iterations, step {step}");
                Assert.That(it.Divergence, Is.EqualTo(reference.DivergenceIterations), $"divergence iterations, step {step}");
            }
            TestScenes.AssertMatchesTheReference(solver.ReadState(), reference,
                $"CPU Dfsph, {reference.Count} particles, 2 steps ({solver.LastIterations.Density} density, {solver.LastIterations.Divergence} divergence iterations)");
        }

        [Test]
        public void WcsphMatchesTheReferenceOverTwoSteps()
        {
            FluidScene scene = Block(PressureMethod.Wcsph);
            using var solver = new FluidSolver(device, scene);
            var reference = new WcsphReference(scene);
            solver.Step(2);
            reference.Step(2);
            TestScenes.AssertMatchesTheReference(solver.ReadState(), reference, $"CPU Wcsph, {reference.Count} particles, 2 steps");
        }

        [Test]
        public void ADfsphBlockFallsAndLandsWithNoNaNAndWithinTheDensityTolerance()
        {
            // 512 particles dropped 4 cm into the settling box: 60 clocked steps take them onto the floor and into the walls.
            FluidScene scene = TestScenes.SettlingBlock();
            scene.Settings = FluidSettings.Water();
            scene.Blocks[0] = new FluidBlock(new Box(new Vector3(0.02f, 0.04f, 0.02f), new Vector3(0.18f, 0.2f, 0.18f)));
            using var solver = new FluidSolver(device, scene);
            double compressionSum = 0, fastest = 0;
            long densityIterations = 0;
            const int steps = 60;
            for (int step = 0; step < steps; step++)
            {
                solver.Step();
                SolverIterations it = solver.LastIterations;
                Assert.That(it.HitLimit, Is.False, $"a solve stopped at MaxIterations in step {step}");
                densityIterations += it.Density;
                FluidDiagnostics now = FluidDiagnostics.Measure(solver.ReadState(), scene.Settings, scene.Container);
                Assert.That(now.NanCount, Is.Zero, $"NaN in step {step}");
                compressionSum += now.MeanCompression;
                fastest = Math.Max(fastest, now.MaxSpeed);
            }
            FluidDiagnostics d = FluidDiagnostics.Measure(solver.ReadState(), scene.Settings, scene.Container);
            TestContext.Progress.WriteLine($"CPU Dfsph, {d.Particles} particles, {steps} steps to t = {solver.SimulatedTime:0.000} s: mean compression {compressionSum / steps:P3} " +
                $"(last step {d.MeanCompression:P3}, max {d.MaxCompression:P2}), fastest {fastest:0.00} m/s, {(double)densityIterations / steps:0.0} density iterations per step, " +
                $"{d.Penetrations} penetrations, {d.SprayContacts} spray contacts");
            Assert.That(solver.SimulatedTime, Is.GreaterThan(0.1), "the clock took steps long enough for the block to land");
            // MaxDensityError bounds the density each solve predicts; the state after the move exceeds it while the block lands.
            Assert.That(compressionSum / steps, Is.LessThanOrEqualTo(2.5e-3), "mean compression over the steps");
            // A run-away leaves this far behind (issue 7 saw 1,000 m/s in a 0.3 m box).
            double fromTheLid = Math.Sqrt(2 * 9.81 * scene.Container.Size.Y);
            Assert.That(fastest, Is.LessThan(2 * fromTheLid), "twice the speed of a fall from the lid");
        }

        [Test]
        public void InviscidDfsphAfterMuller2003KeepsNoneOfItsForces()
        {
            FluidScene scene = TestScenes.SettlingBlock();
            using var solver = new FluidSolver(device, scene);
            solver.Step(5);
            FluidSettings water = FluidSettings.Water();
            water.Viscosity = 0;
            solver.ApplySettings(water);
            solver.Step();
            ParticleState state = solver.ReadState();
            Assert.That(state.Forces.Max(f => f.Length()), Is.Zero, "Dfsph without viscosity has no force pass");
            Assert.That(state.Pressures.Max(), Is.GreaterThan(0), "and holds the fluid by pressure");
        }

        [Test]
        public void ASwitchToWcsphRunsAndKeepsTheFluidInOnePiece()
        {
            FluidScene scene = TestScenes.SettlingBlock();
            scene.Settings = FluidSettings.Water();
            using var solver = new FluidSolver(device, scene);
            solver.Step(5);
            FluidSettings wcsph = scene.Settings.Clone();
            wcsph.Method = PressureMethod.Wcsph;
            wcsph.AdaptiveTimeStep = true;
            solver.ApplySettings(wcsph);
            solver.Step(20);
            Assert.That(solver.Settings.Method, Is.EqualTo(PressureMethod.Wcsph));
            ParticleState state = solver.ReadState();
            FluidDiagnostics d = FluidDiagnostics.Measure(state, solver.Settings, scene.Container);
            Assert.That(d.NanCount, Is.Zero);
            Assert.That(state.Pressures.Max(), Is.GreaterThan(0), "Wcsph's equation of state holds the fluid");
            Assert.That(d.MaxSpeed, Is.LessThan(2 * Math.Sqrt(2 * 9.81 * scene.Container.Size.Y)), "twice the speed of a fall from the lid");
        }
    }
}
