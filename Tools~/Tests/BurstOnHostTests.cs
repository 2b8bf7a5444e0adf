using System;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The Burst solver (Runtime/Burst, unchanged) on the executable stand-ins of Tools~/UnityRuntime,
    /// beside the Vulkan solver: checks Tests/Runtime/BurstSolverTests cannot make, because Unity has
    /// no second solver to hold the Burst one against in -nographics.
    /// </summary>
    public class BurstOnHostTests
    {
        // 9.81 m/s^2: the sound-speed and velocity limit sets the step; 3e4 m/s^2: the acceleration limit does.
        [TestCase(-9.81f, 20)]
        [TestCase(-3e4f, 5)]
        public void TheAdaptiveClockMatchesTheGpuSolvers(float gravity, int substeps)
        {
            FluidScene scene = TestScenes.SettlingBlock();
            scene.Settings.AdaptiveTimeStep = true;
            scene.Settings.Gravity = new System.Numerics.Vector3(0, gravity, 0);
            using var burst = new BurstFluidSolver(scene);
            using var gpu = new FluidSolver(Gpu.Device, scene);
            burst.Step(substeps);
            gpu.Step(substeps);
            TestContext.Progress.WriteLine($"{substeps} adaptive substeps at g = {gravity} m/s^2: Burst {burst.SimulatedTime * 1e3:0.000000} ms, Vulkan {gpu.SimulatedTime * 1e3:0.000000} ms");
            Assert.That(gpu.SimulatedTime, Is.LessThan(substeps * scene.Settings.TimeStep * 0.999), "the scene should make the adaptive step shorter than the fixed one");
            Assert.That(burst.SimulatedTime, Is.EqualTo(gpu.SimulatedTime).Within(1e-5 * gpu.SimulatedTime));
        }

        [Test]
        public void AFixedStepAdvancesTheClockByExactlyTheSubsteps()
        {
            FluidScene scene = TestScenes.SettlingBlock();
            using var burst = new BurstFluidSolver(scene);
            burst.Step(3);
            burst.Step(4);
            Assert.That(burst.StepCount, Is.EqualTo(7));
            Assert.That(burst.SimulatedTime, Is.EqualTo(7.0 * scene.Settings.TimeStep).Within(1e-12));
        }

        [Test]
        public void ItsArraysAreGoneAfterDispose()
        {
            var burst = new BurstFluidSolver(TestScenes.SettlingBlock());
            var positions = burst.Positions;
            burst.Dispose();
            Assert.That(burst.Positions.IsCreated, Is.False);
            Assert.Throws<ObjectDisposedException>(() => _ = positions[0], "a copy taken before Dispose");
        }
    }
}
