using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>The safety clamp counts what it catches, on the GPU: the fluid body as penetrations, spray apart.</summary>
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class ClampCountTests
    {
        readonly string deviceName;

        public ClampCountTests(string deviceName) => this.deviceName = deviceName;

        IComputeDevice Device => Devices.Named(deviceName);

        [Test]
        public void ALoneParticleHittingTheFloorIsASprayContact()
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.2f, 0.2f, 0.2f)), Settings = FluidSettings.Seed2003() };
            scene.Particles.Add(new FluidParticle(new Vector3(0.1f, 0.01f, 0.1f), new Vector3(0, -2, 0)));
            using var solver = new FluidSolver(Device, scene);
            solver.Step(50);
            var (penetrations, spray) = solver.ClampCatches;
            Assert.That(spray, Is.GreaterThan(0), "a particle alone is far below 0.9 rho0, and it reached the floor");
            Assert.That(penetrations, Is.EqualTo(0));
        }

        [Test]
        public void TheSeedMethodsWallsOnlyClampSoItsFluidIsCaught()
        {
            // Muller2003 has no boundary pressure: a block resting on the floor is held there by the clamp alone.
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.2f, 0.2f, 0.2f)), Settings = FluidSettings.Seed2003() };
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.2f, 0.1f, 0.2f))));
            using var solver = new FluidSolver(Device, scene);
            solver.Step(200);
            ParticleState state = solver.ReadState();
            Assert.That(state.Penetrations, Is.GreaterThan(0));
            Assert.That(state.Penetrations, Is.EqualTo(solver.ClampCatches.penetrations), "the state carries the count it was read with");
        }
    }
}
