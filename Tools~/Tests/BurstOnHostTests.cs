using System;
using System.Globalization;
using System.IO;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Rill.Sph.Core;
using Vector3 = System.Numerics.Vector3;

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

        // The Burst jobs still have the walls and solve of the previous release (half-space integrals with a contact layer,
        // ungated warm start); Dfsph.compute and DfsphReference have the mirrors, the contact and the new solve (issue 18).
        // The jobs follow when the kernels are ported to the Burst device (issue 19); until then the two cannot agree.
        [Test, Ignore("Burst Dfsph keeps the previous walls and solve until issue 19 ports the kernels")]
        public void DfsphTakesTheVulkanSolversStepsAndIterations()
        {
            // BurstSolverTests' falling block thrown down and sideways at 2.9 m/s: the CFL condition shortens the steps from
            // the start, and the landing brings in the wall terms and the clamp.
            FluidScene scene = TestScenes.SettlingBlock();
            scene.Settings = FluidSettings.Water();
            scene.Blocks[0] = new FluidBlock(new Box(new Vector3(0.02f, 0.04f, 0.02f), new Vector3(0.18f, 0.2f, 0.18f)), new Vector3(1.5f, -2.5f, 0));
            using var burst = new BurstFluidSolver(scene);
            using var gpu = new FluidSolver(Gpu.Device, scene);
            const int steps = 40;
            for (int step = 0; step < steps; step++)
            {
                burst.Step();
                gpu.Step();
                Assert.That(burst.LastIterations.Density, Is.EqualTo(gpu.LastIterations.Density), $"density iterations, step {step}");
                Assert.That(burst.LastIterations.Divergence, Is.EqualTo(gpu.LastIterations.Divergence), $"divergence iterations, step {step}");
            }
            ParticleState b = burst.ReadState(), g = gpu.ReadState();
            double gap = 0, worstPressure = 0, maxPressure = 0;
            for (int i = 0; i < b.Count; i++)
            {
                gap = Math.Max(gap, (new Double3(b.Positions[i]) - new Double3(g.Positions[i])).Length);
                worstPressure = Math.Max(worstPressure, Math.Abs(b.Pressures[i] - g.Pressures[i]));
                maxPressure = Math.Max(maxPressure, g.Pressures[i]);
            }
            double h = scene.Settings.SmoothingRadius;
            TestContext.Progress.WriteLine($"Dfsph, {b.Count} particles, {steps} steps: Burst {burst.SimulatedTime:0.000000} s, Vulkan {gpu.SimulatedTime:0.000000} s; " +
                $"positions within {gap / h:E2} h, pressures within {worstPressure / maxPressure:E2} of the largest; " +
                $"penetrations {b.Penetrations}/{g.Penetrations}, spray contacts {b.SprayContacts}/{g.SprayContacts}");
            Assert.That(gpu.SimulatedTime, Is.LessThan(steps * scene.Settings.TimeStep * 0.999), "the CFL condition should have shortened some steps");
            Assert.That(burst.SimulatedTime, Is.EqualTo(gpu.SimulatedTime).Within(1e-5 * gpu.SimulatedTime));
            Assert.That(gap, Is.LessThanOrEqualTo(1e-3 * h));
            Assert.That(worstPressure, Is.LessThanOrEqualTo(1e-3 * maxPressure));
            Assert.That(g.Penetrations, Is.GreaterThan(0), "the landing should reach the clamp");
            Assert.That(b.Penetrations, Is.EqualTo(g.Penetrations).Within(0.02 * g.Penetrations + 1));
            Assert.That(b.SprayContacts, Is.EqualTo(g.SprayContacts).Within(0.02 * g.SprayContacts + 1));
        }

        // The constants the jobs keep apart from the cbuffers must be the shaders' #defines.
        [TestCase("Runtime/Shaders/Methods/Dfsph/Dfsph.compute", "MAX_DECOMPRESSION_RATE", DfsphDefines.MaxDecompressionRate)]
        [TestCase("Runtime/Shaders/Methods/Dfsph/Dfsph.compute", "DIVERGENCE_SOLVE", DfsphDefines.DivergenceSolve)]
        [TestCase("Runtime/Shaders/Methods/Dfsph/Dfsph.compute", "DENSITY_SOLVE", DfsphDefines.DensitySolve)]
        [TestCase("Runtime/Shaders/Time/Integrate.compute", "SPRAY_DENSITY", IntegrateJob.SprayDensity)]
        [TestCase("Runtime/Shaders/Boundaries/ContainerWalls.hlsl", "CONTACT_VOLUME", SphMath.ContactVolume)]
        [TestCase("Runtime/Shaders/Boundaries/Colliders.hlsl", "MAX_COLLIDERS", FluidCollider.MaxColliders)]
        public void TheJobsConstantsAreTheShadersDefines(string shader, string define, float value)
        {
            string source = File.ReadAllText(Path.Combine(PackageRoot.Path, shader));
            Match m = Regex.Match(source, $@"^#define\s+{define}\s+([-+0-9.eE]+)\s*(//.*)?$", RegexOptions.Multiline);
            Assert.That(m.Success, $"{shader} defines {define} as a number");
            Assert.That(value, Is.EqualTo(float.Parse(m.Groups[1].Value, CultureInfo.InvariantCulture)), $"{define} of {shader}");
        }
    }
}
