using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class SortTests
    {
        readonly string deviceName;

        public SortTests(string deviceName) => this.deviceName = deviceName;

        public enum Keys { Random, AllEqual, Reversed }

        [Test]
        public void BitonicSortEqualsArraySort([Values(1, 2, 3, 255, 256, 257, 4097, 65536)] int count, [Values] Keys pattern)
        {
            IComputeDevice device = Devices.Named(deviceName);
            int padded = PairSorter.PaddedCount(count);
            var random = new Random(count * 3 + (int)pattern);
            var keys = new uint[padded];
            var indices = new uint[padded];
            for (int i = 0; i < padded; i++)
            {
                keys[i] = i >= count ? uint.MaxValue
                    : pattern == Keys.Random ? (uint)random.Next(0, Math.Max(2, count / 4))
                    : pattern == Keys.AllEqual ? 7u
                    : (uint)(count - i);
                indices[i] = (uint)i;
            }
            var expected = Enumerable.Range(0, count).Select(i => ((ulong)keys[i] << 32) | indices[i]).ToArray();
            Array.Sort(expected);

            IComputeShader shader = device.LoadShader("NeighbourGrid");
            var buffers = new List<IComputeBuffer>();
            using IComputeBuffer keyBuffer = device.CreateBuffer(ComputeBufferKind.Structured, padded, 4);
            using IComputeBuffer indexBuffer = device.CreateBuffer(ComputeBufferKind.Structured, padded, 4);
            var p = new ParticleBuffers { Count = count, Capacity = count };
            p.Constants = Buffer(device, buffers, ComputeBufferKind.Constant, 1, System.Runtime.InteropServices.Marshal.SizeOf<FluidConstants>());
            p.LiveCount = Buffer(device, buffers, ComputeBufferKind.Structured, 1, 4);
            keyBuffer.SetData(keys);
            indexBuffer.SetData(indices);
            p.Constants.SetData(new[] { new FluidConstants { Capacity = (uint)count, SortCount = (uint)padded } });
            p.LiveCount.SetData(new[] { (uint)count });
            FrameSchedule frame = Frame(device, p, buffers);

            var sorter = new PairSorter(shader, frame, padded);
            sorter.Bind(keyBuffer, indexBuffer, p);
            frame.BeginFrame(-1, 0);
            sorter.Sort();

            keyBuffer.GetData(keys);
            indexBuffer.GetData(indices);
            var actual = Enumerable.Range(0, count).Select(i => ((ulong)keys[i] << 32) | indices[i]).ToArray();
            Assert.That(actual, Is.EqualTo(expected));
            Assert.That(keys.Skip(count), Is.All.EqualTo(uint.MaxValue));
            foreach (IComputeBuffer b in buffers) b.Dispose();
        }

        static IComputeBuffer Buffer(IComputeDevice device, List<IComputeBuffer> buffers, ComputeBufferKind kind, int n, int stride)
        {
            IComputeBuffer b = device.CreateBuffer(kind, n, stride);
            buffers.Add(b);
            return b;
        }

        /// <summary>A frame schedule of the test's own, its buffers released with the others.</summary>
        static FrameSchedule Frame(IComputeDevice device, ParticleBuffers p, List<IComputeBuffer> buffers) =>
            new FrameSchedule(device, p, (kind, n, stride) => Buffer(device, buffers, kind, n, stride));

        public enum Cells { Random, OneCell, Reversed, Runs }

        /// <summary>
        /// The counting sort equals a stable sort by cell of the unsorted arrays, whatever order its atomics
        /// ran in, with one and two levels of sums (64 x 8192 cells take one, one more cell two).
        /// Ids are a permutation, so order by id and order by unsorted index are told apart.
        /// </summary>
        [TestCase(1, 1, Cells.OneCell)]
        [TestCase(2, 3, Cells.OneCell)]
        [TestCase(30000, 64, Cells.Random)]
        [TestCase(257, 1024, Cells.Random)]
        [TestCase(4097, 1025, Cells.Random)]
        [TestCase(4097, 1025, Cells.OneCell)]
        [TestCase(30000, 20000, Cells.Random)]
        [TestCase(30000, 20000, Cells.Reversed)]
        [TestCase(30000, 20000, Cells.Runs)]
        [TestCase(5000, 64 * 8192, Cells.Random)]
        [TestCase(5000, 64 * 8192 + 1, Cells.Random)]
        [TestCase(70000, 3 * 1024 * 1024 + 5, Cells.Random)]
        public void CountingSortIsStable(int count, int cellCount, Cells pattern)
        {
            IComputeDevice device = Devices.Named(deviceName);
            var random = new Random(count + cellCount + (int)pattern);
            // A row of cells along x, h = 1 and a quarter-h cell width: cell k holds x in [k/4, (k+1)/4).
            var container = new Box(Vector3.Zero, new Vector3(cellCount / 4f, 1, 1));
            var settings = new FluidSettings { SmoothingRadius = 1f };
            var grid = new CellGrid(container, settings.SmoothingRadius);
            Assert.That(grid.CellCount, Is.EqualTo(cellCount));

            var keys = new uint[count];
            var positions = new Vector4[count];
            var velocities = new Vector4[count];
            var ids = Enumerable.Range(0, count).Select(i => (uint)i).ToArray();
            random.Shuffle(ids);
            for (int i = 0; i < count; i++)
            {
                keys[i] = pattern switch
                {
                    Cells.Random => (uint)random.Next(cellCount),
                    Cells.OneCell => (uint)(cellCount / 2),
                    Cells.Reversed => (uint)((long)(count - 1 - i) * cellCount / count),
                    _ => (uint)((i / 37 * 7919) % cellCount),
                };
                positions[i] = new Vector4((keys[i] + 0.5f) / 4, 0.5f, 0.5f, i);
                velocities[i] = new Vector4(i, -i, 2 * i, 0);
            }
            Assert.That(Enumerable.Range(0, count).All(i => grid.CellKey(grid.CellOf(new Vector3(positions[i].X, 0.5f, 0.5f))) == keys[i]),
                "every position lies in the cell of its key");

            var buffers = new List<IComputeBuffer>();
            IComputeBuffer Buffer(int n, int stride)
            {
                IComputeBuffer b = device.CreateBuffer(ComputeBufferKind.Structured, n, stride);
                buffers.Add(b);
                return b;
            }
            var p = new ParticleBuffers
            {
                Count = count,
                Capacity = count,
                Positions = Buffer(count, 16), Velocities = Buffer(count, 16), Ids = Buffer(count, 4),
                SortedPositions = Buffer(count, 16), SortedVelocities = Buffer(count, 16), SortedIds = Buffer(count, 4),
                Forces = Buffer(count, 16),
            };
            p.Constants = device.CreateBuffer(ComputeBufferKind.Constant, 1, System.Runtime.InteropServices.Marshal.SizeOf<FluidConstants>());
            buffers.Add(p.Constants);
            p.LiveCount = Buffer(1, 4);
            try
            {
                p.Positions.SetData(positions);
                p.Velocities.SetData(velocities);
                p.Ids.SetData(ids);
                p.Constants.SetData(new[] { FluidConstants.Create(settings, container, grid, count) });
                p.LiveCount.SetData(new[] { (uint)count });
                FrameSchedule frame = Frame(device, p, buffers);

                int[] order = Enumerable.Range(0, count).OrderBy(i => keys[i]).ThenBy(i => i).ToArray();
                var starts = new uint[cellCount + 1];
                foreach (uint k in keys)
                    starts[k + 1]++;
                for (int c = 0; c < cellCount; c++)
                    starts[c + 1] += starts[c];

                using var sort = new CountingSpatialSort(device, p, frame, cellCount);
                // Several builds: each sees the counts the last one cleared, and each is another chance for the
                // atomics to run out of order (a CPU driver often runs them in order).
                for (int build = 0; build < 4; build++)
                {
                    // What the last substep's force passes left: the sort starts every slot at zero again.
                    p.Forces.SetData(velocities);
                    frame.BeginFrame(-1, 0);
                    sort.Build();
                    var sortedIds = new uint[count];
                    var sortedPositions = new Vector4[count];
                    var sortedVelocities = new Vector4[count];
                    var cellStarts = new uint[cellCount + 1];
                    p.SortedIds.GetData(sortedIds);
                    p.SortedPositions.GetData(sortedPositions);
                    p.SortedVelocities.GetData(sortedVelocities);
                    sort.CellStarts.GetData(cellStarts);
                    AssertSame(cellStarts, starts, $"CellStarts, build {build}");
                    AssertSame(sortedIds, order.Select(i => ids[i]).ToArray(), $"ids, build {build}");
                    AssertSame(sortedPositions, order.Select(i => positions[i]).ToArray(), $"positions, build {build}");
                    AssertSame(sortedVelocities, order.Select(i => velocities[i]).ToArray(), $"velocities, build {build}");
                    var forces = new Vector4[count];
                    p.Forces.GetData(forces);
                    AssertSame(forces, new Vector4[count], $"forces, build {build}");
                }
            }
            finally
            {
                foreach (IComputeBuffer b in buffers)
                    b.Dispose();
            }
        }

        // NUnit's collection equality is slow on millions of entries; this names the first difference.
        static void AssertSame<T>(T[] actual, T[] expected, string what) where T : IEquatable<T>
        {
            Assert.That(actual.Length, Is.EqualTo(expected.Length), what);
            for (int i = 0; i < actual.Length; i++)
                if (!actual[i].Equals(expected[i]))
                    Assert.Fail($"{what}: entry {i} is {actual[i]}, expected {expected[i]}");
        }

        [Test]
        public void ScanLevelsCoverEveryCell([Values(1, 64, 65, 64 * 8192, 64 * 8192 + 1, CellGrid.MaxCells)] int cells)
        {
            var levels = CountingSpatialSort.ScanLevels(cells);
            int below = cells;
            int first = 0;
            foreach (var (levelFirst, count) in levels)
            {
                Assert.That(levelFirst, Is.EqualTo(first));
                int per = first == 0 ? CountingSpatialSort.CellsPerRun : CountingSpatialSort.ItemsPerScanBlock;
                Assert.That(count, Is.EqualTo((below + per - 1) / per));
                first += count;
                below = count;
            }
            Assert.That(levels[^1].count, Is.LessThanOrEqualTo(CountingSpatialSort.ItemsPerScanBlock), "the top level is one group");
        }
    }
}
