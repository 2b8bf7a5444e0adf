using NUnit.Framework;
using Rill.Sph.Core;
using Rill.Sph.Host.Validation;

namespace Rill.Sph.Tests.Host
{
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class ConservationTests
    {
        readonly string deviceName;

        public ConservationTests(string deviceName) => this.deviceName = deviceName;

        IComputeDevice Device => Devices.Named(deviceName);

        [Test]
        public void AFreeBlobKeepsItsMomentum()
        {
            // No gravity, and walls so far away that no particle reaches them: the pair forces of
            // eq. 10 and eq. 14 are antisymmetric, so total momentum may only drift by rounding.
            var (drift, scale, reachedWall) = Cases.Momentum(Device, CaseSize.Small);
            TestContext.Progress.WriteLine($"momentum drift {drift:E3} against sum m|v| {scale:E3}");
            Assert.That(reachedWall, Is.False, "a particle reached a wall, so momentum need not be conserved");
            Assert.That(drift, Is.LessThanOrEqualTo(1e-5 * scale));
        }
    }
}
