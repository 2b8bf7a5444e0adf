using System.Collections.Generic;
using System.Linq;
using System.Runtime.InteropServices;
using NUnit.Framework;
using Rill.Sph.Core;
using Rill.Sph.Host.Vulkan;
using Vector3 = System.Numerics.Vector3;

namespace Rill.Sph.Tests.Host
{
    /// <summary>What emitters and drains cost on the Vulkan device (dispatches, readbacks) and their structs against SPIR-V.</summary>
    public class EmitterContractTests
    {
        /// <summary>
        /// A scene without emitters and drains pays nothing for them: no emitting or draining kernel. With them, the
        /// emitters' three and the drains' count commit appear, and still nothing is read back: the live count is the
        /// GPU's. Counted over a frame of ten fixed Muller2003 steps.
        /// </summary>
        [Test]
        public void ASceneWithNeitherDispatchesNothingNew()
        {
            FluidScene plain = TestScenes.SettlingBlock();
            Assert.That(plain.Settings.AdaptiveTimeStep, Is.False);
            var (kernels, readbacks) = CountFrame(plain);
            Assert.That(kernels.Keys.Where(k => k.StartsWith("Emitters.") || k.EndsWith("Draining") || k.EndsWith("CommitSortedCount")), Is.Empty);
            Assert.That(readbacks, Is.Zero, "readbacks in a frame of 10 fixed-step Muller2003 substeps");
            // Per substep: the counting sort's five, density, the pressure force, viscosity (a force module), the clock, integrate
            // and the substep's end; BeginFrame once.
            Assert.That(kernels.Values.Sum(), Is.EqualTo(10 * 11 + 1), string.Join(", ", kernels.Select(k => $"{k.Key} {k.Value}")));

            FluidScene busy = plain.Clone();
            busy.Emitters.Add(Emitter.Box(new Vector3(0.12f, 0.25f, 0.12f), new Vector3(0.04f, 0.04f, 0.04f), new Vector3(0, -3, 0), 800f, 0, 0.05f));
            busy.Drains.Add(Drain.Sphere(new Vector3(0.2f, 0.05f, 0.2f), 0.03f));
            var (busyKernels, busyReadbacks) = CountFrame(busy);
            Assert.That(busyKernels.Keys, Has.Some.EqualTo("Emitters.EmitParticles").And.Some.EqualTo("CountingSort.CountCellsDraining"));
            Assert.That(busyReadbacks, Is.Zero, "the live count stays on the GPU");
            Assert.That(busyKernels.Values.Sum() - kernels.Values.Sum(), Is.EqualTo(10 * 4),
                "per substep, the emitters' plan, emission and count commit, and the drains' count commit");
        }

        static (Dictionary<string, int> kernels, long readbacks) CountFrame(FluidScene scene)
        {
            var device = new CountingDevice(Gpu.Device);
            using var solver = new FluidSolver(device, scene);
            device.Dispatches.Clear();
            long before = Gpu.Device.Readbacks;
            solver.Advance(10 * (double)scene.Settings.TimeStep);
            long readbacks = Gpu.Device.Readbacks - before;
            return (device.Dispatches, readbacks);
        }

        /// <summary>The C# mirrors of the emitter and drain structs against SPIR-V reflection: cbuffer offsets, buffer strides.</summary>
        [TestCase("CountingSort", "CountCellsDraining")]
        [TestCase("NeighbourGrid", "ComputeCellKeysDraining")]
        public void TheDrainLayoutsEqualSpirvReflection(string shader, string kernel)
        {
            var compiled = (VulkanComputeShader)Gpu.Device.LoadShader(shader);
            SpirvReflection reflection = compiled.Reflect(compiled.FindKernel(kernel));
            SpirvBinding block = reflection.Bindings.Single(b => b.Name == "DrainConstants");
            var fields = typeof(DrainConstants).GetFields().Where(f => !f.IsStatic).Select(f => (f.Name, (int)Marshal.OffsetOf<DrainConstants>(f.Name))).ToList();
            Assert.That(block.Members, Is.EqualTo(fields), "names and offsets, in order");
            Assert.That(reflection.Bindings.Single(b => b.Name == "DrainVolumes").ArrayStride, Is.EqualTo(Marshal.SizeOf<DrainVolume>()));
            Assert.That(Marshal.SizeOf<DrainConstants>() % 16, Is.EqualTo(0));
        }

        [Test]
        public void TheEmissionBatchStrideEqualsSpirvReflection()
        {
            var compiled = (VulkanComputeShader)Gpu.Device.LoadShader("Emitters");
            SpirvReflection reflection = compiled.Reflect(compiled.FindKernel("EmitParticles"));
            Assert.That(reflection.Bindings.Single(b => b.Name == "EmissionBatches").ArrayStride, Is.EqualTo(Marshal.SizeOf<EmissionBatch>()));
            Assert.That(reflection.Bindings.Single(b => b.Name == "EmitterPoints").ArrayStride, Is.EqualTo(16));
            Assert.That(Marshal.SizeOf<EmissionBatch>() % 16, Is.EqualTo(0));
        }
    }
}
