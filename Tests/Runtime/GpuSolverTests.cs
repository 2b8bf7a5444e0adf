using System.Linq;
using NUnit.Framework;
using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph.Tests
{
    /// <summary>The package's compute shaders, compiled by Unity for this platform, against the reference.</summary>
    [Category("GPU")]
    public class GpuSolverTests
    {
        UnityComputeDevice device;

        [SetUp]
        public void Open()
        {
            if (!SystemInfo.supportsComputeShaders)
                Assert.Ignore("This platform has no compute shaders (e.g. -nographics); the CPU device (BurstSolverTests) covers it.");
            device = new UnityComputeDevice(TestScenes.PackageShaders());
        }

        [TearDown]
        public void Close() => device?.Dispose();

        [Test]
        public void OneStepMatchesTheReference([Values] NeighbourSort sort)
        {
            FluidScene scene = TestScenes.SettlingBlock();
            scene.Settings.Sort = sort;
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

        /// <summary>
        /// The emitting and draining kernels as this platform's compiler builds them, and the live-count readback
        /// at an offset through GraphicsBuffer.GetData: the count stays initial + emitted - drained, ids unique.
        /// </summary>
        [Test]
        public void EmittersAndDrainsKeepTheCount([Values] NeighbourSort sort)
        {
            FluidScene scene = TestScenes.SettlingBlock();
            scene.Settings.Sort = sort;
            scene.Emitters.Add(Emitter.Nozzle(new System.Numerics.Vector3(0.12f, 0.25f, 0.12f), -System.Numerics.Vector3.UnitY, 0.02f, 1f, 200f, 0, 0.06f));
            scene.Drains.Add(Drain.Sphere(new System.Numerics.Vector3(0.03f, 0.03f, 0.03f), 0.04f));
            using var solver = new FluidSolver(device, scene);
            int initial = solver.ParticleCount;
            for (int step = 0; step < 200; step++)
            {
                solver.Step();
                Assert.That(solver.ParticleCount, Is.EqualTo(initial + solver.Emitted - solver.Drained), $"step {step}");
            }
            Assert.That(solver.Emitted, Is.EqualTo(scene.Emitters[0].Total));
            Assert.That(solver.Drained, Is.GreaterThan(0));
            ParticleState state = solver.ReadState();
            Assert.That(state.Ids.Distinct().Count(), Is.EqualTo(solver.ParticleCount));
        }
    }
}
