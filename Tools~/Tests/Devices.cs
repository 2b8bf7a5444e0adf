using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The devices a solver test runs on, by name, so that one source tests both: the run's Vulkan device (Gpu) and
    /// one CPU device (BurstComputeDevice, the kernels' jobs on the stand-ins of Tools~/UnityRuntime).
    /// </summary>
    [SetUpFixture]
    public class Devices
    {
        public const string Vulkan = "vulkan", Cpu = "cpu";

        static BurstComputeDevice cpu;

        public static IComputeDevice Named(string name) => name == Cpu ? cpu : (IComputeDevice)Gpu.Device;

        [OneTimeSetUp]
        public void Open() => cpu = new BurstComputeDevice();

        [OneTimeTearDown]
        public void Close() => cpu?.Dispose();
    }
}
