using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The default sort makes a run repeatable bit for bit. Summation order is the one thing that varies
    /// between runs of the same kernels: each neighbour pass adds its pairs in the order of the sorted
    /// arrays, so a sort whose order within a cell follows the GPU's atomics gives different rounding,
    /// which the dynamics then amplify.
    /// </summary>
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class DeterminismTests
    {
        readonly string deviceName;

        public DeterminismTests(string deviceName) => this.deviceName = deviceName;

        IComputeDevice Device => Devices.Named(deviceName);

        const int Steps = 60;

        // About 2,000 particles thrown at a wall, so that they leave their cells and crowd the ones by the
        // wall within the steps run, and the sort has ties to order on every substep.
        static FluidScene ThrownBlock(NeighbourSort sort)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.4f, 0.4f, 0.2f)), Jitter = 0.05f, Seed = 3, Settings = FluidSettings.Seed2003() };
            scene.Settings.Sort = sort;
            scene.Blocks.Add(new FluidBlock(new Box(new Vector3(0.1f, 0, 0), new Vector3(0.38f, 0.3f, 0.2f)), new Vector3(1.5f, -0.5f, 0.3f)));
            return scene;
        }

        (ParticleState state, uint[] slots) Run(NeighbourSort sort)
        {
            using var solver = new FluidSolver(Device, ThrownBlock(sort));
            solver.Step(Steps);
            var slots = new uint[solver.ParticleCount];
            solver.Ids.GetData(slots);
            return (solver.ReadState(), slots);
        }

        internal static void AssertBitIdentical(ParticleState a, ParticleState b, string what)
        {
            Assert.That(a.Positions.Length, Is.EqualTo(b.Positions.Length));
            for (int i = 0; i < a.Positions.Length; i++)
            {
                // Equals on the bits, so that -0 against 0 or two NaNs would still count as a difference.
                if (Bits(a.Positions[i]) != Bits(b.Positions[i]) || Bits(a.Velocities[i]) != Bits(b.Velocities[i]) ||
                    BitConverter.SingleToInt32Bits(a.Densities[i]) != BitConverter.SingleToInt32Bits(b.Densities[i]))
                    Assert.Fail($"{what}: particle {i} differs: position {a.Positions[i]} against {b.Positions[i]}, density {a.Densities[i]} against {b.Densities[i]}");
            }
        }

        static (int, int, int, int) Bits(Vector4 v)
            => (BitConverter.SingleToInt32Bits(v.X), BitConverter.SingleToInt32Bits(v.Y), BitConverter.SingleToInt32Bits(v.Z), BitConverter.SingleToInt32Bits(v.W));

        [Test]
        public void TwoRunsOfTheDefaultSortGiveIdenticalParticles()
        {
            Assert.That(new FluidSettings().Sort, Is.EqualTo(NeighbourSort.Counting), "this test is about the default sort");
            var (first, firstSlots) = Run(NeighbourSort.Counting);
            var (second, secondSlots) = Run(NeighbourSort.Counting);

            int n = firstSlots.Length;
            Assert.That(n, Is.InRange(1500, 4000));
            int moved = Enumerable.Range(0, n).Count(i => firstSlots[i] != i);
            Assert.That(moved, Is.GreaterThan(n / 2), "the sort should have reordered most particles");
            Assert.That(secondSlots, Is.EqualTo(firstSlots), "the order of the particles in the buffers");
            AssertBitIdentical(first, second, "two runs of the counting sort");
        }

        /// <summary>Both sorts order a cell by the unsorted index, so they give the same run, bit for bit.</summary>
        [Test]
        public void CountingAndBitonicSortsGiveIdenticalParticles()
        {
            var (counting, countingSlots) = Run(NeighbourSort.Counting);
            var (bitonic, bitonicSlots) = Run(NeighbourSort.Bitonic);
            Assert.That(countingSlots, Is.EqualTo(bitonicSlots), "the order of the particles in the buffers");
            AssertBitIdentical(counting, bitonic, "counting against bitonic sort");
        }
    }
}
