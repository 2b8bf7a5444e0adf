using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>The kernels on each device against the double-precision all-pairs reference.</summary>
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class GpuVsReferenceTests
    {
        readonly string deviceName;

        public GpuVsReferenceTests(string device) => deviceName = device;

        IComputeDevice Device => Devices.Named(deviceName);

        static FluidScene SettlingBlock(NeighbourSort sort)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.24f, 0.3f, 0.24f)), Jitter = 0.1f, Seed = 11, Settings = FluidSettings.Seed2003() };
            scene.Settings.Sort = sort;
            scene.Blocks.Add(new FluidBlock(new Box(new Vector3(0.02f, 0, 0.02f), new Vector3(0.18f, 0.16f, 0.18f))));
            return scene;
        }

        [Test]
        public void OneStepMatchesTheReference([Values] NeighbourSort sort)
        {
            FluidScene scene = SettlingBlock(sort);
            using var solver = new FluidSolver(Device, scene);
            var reference = new ReferenceSolver(scene);
            solver.Step();
            reference.Step();
            ParticleState gpu = solver.ReadState();

            double maxForce = reference.Forces.Max(f => f.Length);
            Assert.That(maxForce, Is.GreaterThan(0));
            for (int i = 0; i < reference.Count; i++)
            {
                Assert.That(gpu.Densities[i], Is.EqualTo(reference.Densities[i]).Within(1e-5 * reference.Densities[i]), $"density of particle {i}");
                Double3 error = new Double3(gpu.Forces[i]) - reference.Forces[i];
                Assert.That(error.Length, Is.LessThanOrEqualTo(1e-4 * maxForce), $"force of particle {i}");
            }
        }

        [Test]
        public void HundredStepsOfASettlingBlockStayWithinAHundredthOfH([Values] NeighbourSort sort)
        {
            FluidScene scene = SettlingBlock(sort);
            using var solver = new FluidSolver(Device, scene);
            var reference = new ReferenceSolver(scene);
            solver.Step(100);
            reference.Step(100);
            ParticleState gpu = solver.ReadState();

            double h = scene.Settings.SmoothingRadius, worst = 0, moved = 0;
            var start = ParticleLattice.Fill(scene);
            for (int i = 0; i < reference.Count; i++)
            {
                worst = Math.Max(worst, (new Double3(gpu.Positions[i]) - reference.Positions[i]).Length);
                moved = Math.Max(moved, (reference.Positions[i] - new Double3(start[i].Position)).Length);
            }
            TestContext.Progress.WriteLine($"largest gap to the reference {worst / h:0.00000} h; largest displacement {moved / h:0.000} h");
            Assert.That(moved, Is.GreaterThan(0.05 * h), "the block should move noticeably in 100 steps");
            Assert.That(worst, Is.LessThanOrEqualTo(0.01 * h));
        }

        [Test]
        public void InviscidStepMatchesTheReference()
        {
            FluidScene scene = SettlingBlock(NeighbourSort.Counting);
            scene.Settings.Viscosity = 0;
            using var solver = new FluidSolver(Device, scene);
            var reference = new ReferenceSolver(scene);
            solver.Step(2);
            reference.Step(2);
            ParticleState gpu = solver.ReadState();
            double maxForce = reference.Forces.Max(f => f.Length);
            for (int i = 0; i < reference.Count; i++)
                Assert.That((new Double3(gpu.Forces[i]) - reference.Forces[i]).Length, Is.LessThanOrEqualTo(1e-4 * maxForce));
        }
    }
}
