using System;
using System.Globalization;
using System.IO;
using System.Numerics;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The neighbour list changes no result: every pass adds the same terms in the same order through the
    /// list as through the cells, so a run that lists neighbours and one that searches the cells in every
    /// pass give the same particles bit for bit, with every method, including particles that overflow the
    /// list and are searched in the cells anyway. (NeighbourSearchTests compares the neighbour sets with
    /// brute force.)
    /// </summary>
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class NeighbourListTests
    {
        readonly string deviceName;

        public NeighbourListTests(string deviceName) => this.deviceName = deviceName;

        IComputeDevice Device => Devices.Named(deviceName);

        const int Steps = 12;

        // A moving block, and a clump of 40 particles within h / 4 in the middle of one row of cells, which puts
        // more than the row's first 32 candidates in front of the neighbours of everything near it.
        static FluidScene BlockAndClump(PressureMethod method)
        {
            FluidSettings settings = method == PressureMethod.Muller2003 ? FluidSettings.Seed2003() : FluidSettings.Water();
            settings.Method = method;
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.4f, 0.3f, 0.2f)), Jitter = 0.05f, Seed = 7, Settings = settings };
            scene.Blocks.Add(new FluidBlock(new Box(new Vector3(0.02f, 0, 0), new Vector3(0.22f, 0.2f, 0.2f)), new Vector3(1f, 0, 0.2f)));
            var random = new Random(3);
            float h = settings.SmoothingRadius, reach = h / 4;
            var corner = new Vector3(0.3f, (MathF.Floor(0.1f / h) + 0.375f) * h, (MathF.Floor(0.1f / h) + 0.375f) * h);
            for (int k = 0; k < 40; k++)
                scene.Particles.Add(new FluidParticle(corner + reach * new Vector3((float)random.NextDouble(), (float)random.NextDouble(), (float)random.NextDouble())));
            return scene;
        }

        [TestCase(PressureMethod.Dfsph)]
        [TestCase(PressureMethod.Wcsph)]
        [TestCase(PressureMethod.Muller2003)]
        public void ListedAndSearchedNeighboursGiveIdenticalParticles(PressureMethod method)
        {
            ParticleState listed, searched;
            using (var solver = new FluidSolver(Device, BlockAndClump(method)))
            {
                Assert.That(solver.NeighbourListWords, Is.GreaterThan(0), "the list is on by default for these settings");
                solver.Step();
                int overflows = solver.NeighbourListOverflows();
                Assert.That(overflows, Is.InRange(40, solver.ParticleCount / 4), "the clump overflows the list and most particles fit");
                solver.Step(Steps - 1);
                listed = solver.ReadState();
            }
            using (var solver = new FluidSolver(Device, BlockAndClump(method)) { ListNeighbours = false })
            {
                Assert.That(solver.NeighbourListWords, Is.EqualTo(0));
                solver.Step(Steps);
                searched = solver.ReadState();
            }
            DeterminismTests.AssertBitIdentical(listed, searched, $"{method}, listed against searched");
        }

        [Test]
        public void TheListIsOffWhereMostParticlesWouldOverflowIt()
        {
            FluidSettings settings = FluidSettings.Water();
            Assert.That(NeighbourList.Fits(settings), Is.True, "Water's h = 2 spacings");
            settings.SmoothingRadius = 3 * settings.ParticleSpacing;
            Assert.That(NeighbourList.Fits(settings), Is.False, "h = 3 spacings: about 68 candidates in the middle row");
        }

        // NeighbourList (the overflow count, the encoding's tests) mirrors the shader's layout.
        [TestCase("LIST_WORDS", (long)NeighbourList.ListWords)]
        [TestCase("LIST_ROWS", (long)NeighbourList.Rows)]
        [TestCase("LIST_CELL_WORD", (long)NeighbourList.CellWord)]
        [TestCase("LIST_STATE_WORD", (long)NeighbourList.StateWord)]
        [TestCase("LIST_BACKSTEP_BITS", (long)NeighbourList.BackstepBits)]
        [TestCase("LIST_MAX_BACKSTEP", (long)NeighbourList.MaxBackstep)]
        [TestCase("LIST_OVERFLOW", (long)NeighbourList.Overflow)]
        public void TheListsLayoutIsTheShadersDefines(string define, long value)
        {
            string source = File.ReadAllText(Path.Combine(PackageRoot.Path, "Runtime/Shaders/Common/NeighbourList.hlsl"));
            Match m = Regex.Match(source, $@"^#define\s+{define}\s+(0x[0-9a-fA-F]+|[0-9]+)u?\s*$", RegexOptions.Multiline);
            Assert.That(m.Success, $"NeighbourList.hlsl defines {define} as an integer");
            string digits = m.Groups[1].Value;
            long defined = digits.StartsWith("0x") ? long.Parse(digits.Substring(2), NumberStyles.HexNumber) : long.Parse(digits);
            Assert.That(value, Is.EqualTo(defined), define);
        }
    }
}
