using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The non-pressure forces as modules (NonPressureForces): each substep of every method adds each module's force once
    /// into Forces, cleared by the sort, and a scene without a force runs none of its kernels.
    /// </summary>
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class ForceModuleTests
    {
        readonly string deviceName;

        public ForceModuleTests(string deviceName) => this.deviceName = deviceName;

        IComputeDevice Device => Devices.Named(deviceName);

        const int Substeps = 3;

        // Muller2003's settling block, or the cubic-spline methods' block against the floor and two walls, moving.
        static FluidScene Block(PressureMethod method, float viscosity)
        {
            FluidScene scene;
            if (method == PressureMethod.Muller2003)
            {
                scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.24f, 0.3f, 0.24f)), Jitter = 0.1f, Seed = 11, Settings = FluidSettings.Seed2003() };
                scene.Blocks.Add(new FluidBlock(new Box(new Vector3(0.02f, 0, 0.02f), new Vector3(0.18f, 0.16f, 0.18f)), new Vector3(0.3f, 0, 0)));
            }
            else
            {
                scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.16f, 0.2f, 0.12f)), Jitter = 0.1f, Seed = 5, Settings = FluidSettings.Water() };
                scene.Settings.Method = method;
                scene.Settings.ParticleSpacing = 0.02f;
                scene.Settings.SmoothingRadius = 0.04f;
                scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.12f, 0.12f, 0.12f)), new Vector3(0.3f, 0, 0)));
            }
            scene.Settings.Viscosity = viscosity;
            return scene;
        }

        // The method's double reference after the same substeps: its Forces are the last substep's.
        static Double3[] ReferenceForces(FluidScene scene)
        {
            if (scene.Settings.Method == PressureMethod.Muller2003)
            {
                var seed = new ReferenceSolver(scene);
                seed.Step(Substeps);
                return seed.Forces;
            }
            ReferenceParticles reference = scene.Settings.Method == PressureMethod.Dfsph ? new DfsphReference(scene) : new WcsphReference(scene);
            reference.Step(Substeps);
            return reference.Forces;
        }

        (ParticleState state, Dictionary<string, int> dispatches) Run(FluidScene scene)
        {
            var device = new CountingDevice(Device);
            using var solver = new FluidSolver(device, scene);
            device.Dispatches.Clear();
            solver.Step(Substeps);
            return (solver.ReadState(), device.Dispatches);
        }

        static int ViscosityDispatches(Dictionary<string, int> dispatches) =>
            dispatches.Where(d => d.Key.StartsWith("Viscosity.")).Sum(d => d.Value);

        [Test]
        public void ViscosityIsAddedOncePerSubstep([Values] PressureMethod method)
        {
            FluidScene scene = Block(method, method == PressureMethod.Muller2003 ? 10f : 0.5f);
            var (state, dispatches) = Run(scene);
            Assert.That(ViscosityDispatches(dispatches), Is.EqualTo(Substeps), "one viscosity pass per substep");

            // The viscous share of the force: what the reference gives with viscosity less what it gives without.
            Double3[] viscous = ReferenceForces(scene);
            FluidScene inviscid = Block(method, 0);
            Double3[] pressure = ReferenceForces(inviscid);
            double largest = viscous.Max(f => f.Length), viscousShare = viscous.Zip(pressure, (a, b) => (a - b).Length).Max();
            Assert.That(viscousShare, Is.GreaterThan(1e-3 * largest), "viscosity is a visible part of the force");
            // Added twice or kept from an earlier substep, the error would reach the viscous share or the whole force.
            double worst = Enumerable.Range(0, viscous.Length).Max(i => (new Double3(state.Forces[i]) - viscous[i]).Length);
            TestContext.Progress.WriteLine($"{method}: viscous share {viscousShare / largest:E2} of the largest force, worst error {worst / viscousShare:E2} of it");
            Assert.That(worst, Is.LessThanOrEqualTo(0.05 * viscousShare));
        }

        [Test]
        public void WithoutViscosityNoViscosityKernelRuns([Values] PressureMethod method)
        {
            FluidScene scene = Block(method, 0);
            var (state, dispatches) = Run(scene);
            Assert.That(ViscosityDispatches(dispatches), Is.Zero, string.Join(", ", dispatches.Keys));

            Double3[] reference = ReferenceForces(scene);
            double largest = reference.Max(f => f.Length);
            if (method == PressureMethod.Dfsph)
                Assert.That(state.Forces.Max(f => f.Length()), Is.Zero, "Dfsph's pressure acts through its solves: no force without a module");
            else
                for (int i = 0; i < reference.Length; i++)
                    Assert.That((new Double3(state.Forces[i]) - reference[i]).Length, Is.LessThanOrEqualTo(1e-4 * largest), $"force of particle {i}");
        }
    }
}
