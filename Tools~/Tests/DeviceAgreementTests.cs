using System.IO;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;
using Rill.Sph.Host.Validation;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// validate --compare-devices (DeviceAgreement) on small scenes: the first substep on the CPU device within 1e-5 of
    /// Vulkan's for each method, and a CPU device that skips one kernel is caught.
    /// </summary>
    public class DeviceAgreementTests
    {
        // A block thrown at a wall past a still sphere and a moving box: walls, colliders and viscosity all act in the substep.
        static FluidScene ThrownPastColliders(PressureMethod method)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.16f, 0.2f, 0.12f)), Jitter = 0.1f, Seed = 5, Settings = FluidSettings.Water() };
            scene.Settings.Method = method;
            scene.Settings.ParticleSpacing = 0.02f;
            scene.Settings.SmoothingRadius = 0.04f;
            scene.Settings.Viscosity = 0.5f;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.12f, 0.12f, 0.12f)), new Vector3(0.3f, 0, 0)));
            scene.Colliders.Add(FluidCollider.Sphere(new Vector3(0.06f, 0.05f, 0.06f), 0.025f));
            scene.Colliders.Add(FluidCollider.Box(new Vector3(0.125f, 0.06f, 0.06f), new Vector3(0.01f, 0.04f, 0.03f)).Moving(new Vector3(-0.4f, 0.1f, 0)));
            return scene;
        }

        static DeviceAgreement.Comparison Compare(IComputeDevice cpu, PressureMethod method)
        {
            // Not disposed: it would close the shared CPU device.
            var agreement = new DeviceAgreement(cpu, TextWriter.Null);
            agreement.Compare(Gpu.Device, ThrownPastColliders(method), "thrown past colliders");
            return agreement.Comparisons[0];
        }

        [TestCase(PressureMethod.Dfsph), TestCase(PressureMethod.Wcsph), TestCase(PressureMethod.Muller2003)]
        public void TheFirstSubstepAgreesWithin1e5(PressureMethod method)
        {
            DeviceAgreement.Comparison c = Compare(Devices.Named(Devices.Cpu), method);
            TestContext.Progress.WriteLine($"{method}: x {c.Position:E2} h, v {c.Velocity:E2}, p {c.Pressure:E2}, rho {c.Density:E2}, {c.Particles} p.");
            Assert.That(c.Problem, Is.Null);
            Assert.That(c.Particles, Is.GreaterThan(100));
            Assert.That(c.Worst, Is.LessThanOrEqualTo(DeviceAgreement.Limit));
        }

        [Test]
        public void ACpuDeviceWithoutViscosityIsCaught()
        {
            var broken = new CountingDevice(Devices.Named(Devices.Cpu));
            broken.Dropped.Add("Viscosity.AddViscosity");
            DeviceAgreement.Comparison c = Compare(broken, PressureMethod.Dfsph);
            Assert.That(broken.Dispatches["Viscosity.AddViscosity"], Is.GreaterThan(0), "the scene runs the kernel the broken device drops");
            Assert.That(c.Velocity, Is.GreaterThan(DeviceAgreement.Limit));
            Assert.That(c.Worst, Is.GreaterThan(DeviceAgreement.Limit));
        }
    }
}
