using System.IO;
using NUnit.Framework;
using Rill.Sph.Core;
using Rill.Sph.Host.Validation;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// validate --compare-devices (DeviceAgreement) on MethodsVsReferenceTests' block with a still sphere and a moving,
    /// turning box in it (walls, colliders and viscosity all act): the first substep on the CPU device within 1e-5 of
    /// Vulkan's for each method, and a CPU device that skips one kernel is caught.
    /// </summary>
    public class DeviceAgreementTests
    {
        static DeviceAgreement.Comparison Compare(IComputeDevice cpu, PressureMethod method)
        {
            // Not disposed: it would close the shared CPU device.
            var agreement = new DeviceAgreement(cpu, TextWriter.Null);
            agreement.Compare(Gpu.Device, MethodsVsReferenceTests.WithColliders(method), "block with colliders");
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
