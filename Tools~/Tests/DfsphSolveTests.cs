using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>Dfsph's two solves: their relaxed Jacobi iteration converges at every h the settings accept.</summary>
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class DfsphSolveTests
    {
        readonly string deviceName;

        public DfsphSolveTests(string deviceName) => this.deviceName = deviceName;

        IComputeDevice Device => Devices.Named(deviceName);

        /// <summary>
        /// CubicLattice.JacobiBound is the largest eigenvalue of D^-1 A by its Fourier symbol; a power iteration of the
        /// operator itself (Apply's push, then Residual's rate) on a periodic 16^3 lattice, whose wave vectors are every
        /// other one of the bound's grid, reaches it from below.
        /// </summary>
        [TestCase(1.5), TestCase(2.0), TestCase(2.5), TestCase(3.0)]
        public void TheJacobiBoundIsTheLatticeOperatorsLargestEigenvalue(double ratio)
        {
            const int n = 16;
            var kernel = new CubicSpline(ratio);
            int reach = (int)Math.Ceiling(ratio);
            var offsets = (from i in Enumerable.Range(-reach, 2 * reach + 1)
                           from j in Enumerable.Range(-reach, 2 * reach + 1)
                           from k in Enumerable.Range(-reach, 2 * reach + 1)
                           let o = new Double3(i, j, k)
                           where o.Length > 0 && o.Length < ratio
                           select (i, j, k, g: kernel.Gradient(-o, o.Length))).ToList();
            double diagonal = offsets.Sum(o => Double3.Dot(o.g, o.g));
            int Index(int x, int y, int z) => ((x + n) % n * n + (y + n) % n) * n + (z + n) % n;

            var random = new Random(3);
            var c = Enumerable.Range(0, n * n * n).Select(_ => random.NextDouble() - 0.5).ToArray();
            var push = new Double3[c.Length];
            double eigenvalue = 0;
            for (int iteration = 0; iteration < 300; iteration++)
            {
                for (int x = 0; x < n; x++) for (int y = 0; y < n; y++) for (int z = 0; z < n; z++)
                {
                    int i = Index(x, y, z);
                    Double3 u = Double3.Zero;
                    foreach (var o in offsets) u += (c[i] + c[Index(x + o.i, y + o.j, z + o.k)]) * o.g;
                    push[i] = u;
                }
                var next = new double[c.Length];
                for (int x = 0; x < n; x++) for (int y = 0; y < n; y++) for (int z = 0; z < n; z++)
                {
                    int i = Index(x, y, z);
                    double rate = 0;
                    foreach (var o in offsets) rate += Double3.Dot(push[i] - push[Index(x + o.i, y + o.j, z + o.k)], o.g);
                    next[i] = rate / diagonal;
                }
                double norm = Math.Sqrt(next.Sum(v => v * v));
                eigenvalue = norm / Math.Sqrt(c.Sum(v => v * v));
                c = next.Select(v => v / norm).ToArray();
            }
            double bound = CubicLattice.JacobiBound(ratio);
            TestContext.Progress.WriteLine($"h = {ratio} s: power iteration {eigenvalue:0.0000}, Fourier bound {bound:0.0000}, omega {DfsphConstants.RelaxationFor(ratio):0.000}");
            Assert.That(eigenvalue, Is.LessThanOrEqualTo(bound * (1 + 1e-6)));
            Assert.That(eigenvalue, Is.GreaterThanOrEqualTo(0.97 * bound));
            Assert.That(DfsphConstants.RelaxationFor(ratio) * bound, Is.LessThan(2), "every lattice mode shrinks");
        }

        /// <summary>
        /// A 10-layer block at rest on the floor stays near rest for 0.1 s at every h: with a fixed relaxation of 1/2 the
        /// solves' shortest lattice modes grew from h = 2.45 s on, and at 2.5 s the block reached 60 m/s in 15 ms. The
        /// bound leaves room for the lattice's own rearrangement, fastest at h = 1.5 s (7 cm/s by 0.1 s).
        /// </summary>
        [TestCase(1.5f), TestCase(2f), TestCase(2.5f), TestCase(3f)]
        public void ABlockAtRestStaysAtRestAtEveryH(float ratio)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.5f, 1f, 0.5f)), Jitter = 0, Settings = FluidSettings.Water(0.05f) };
            scene.Settings.SmoothingRadius = ratio * scene.Settings.ParticleSpacing;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.5f, 0.5f, 0.5f))));
            using var solver = new FluidSolver(Device, scene);
            // An exploding block shortens the step without end: 40 calls are 200 steps, eight times what rest needs.
            for (int call = 0; call < 40 && solver.SimulatedTime < 0.1; call++)
                solver.Step(5);
            ParticleState state = solver.ReadState();
            double fastest = state.Velocities.Take(state.Count).Max(v => Math.Sqrt(v.X * v.X + v.Y * v.Y + v.Z * v.Z));
            TestContext.Progress.WriteLine($"h = {ratio} s: fastest {fastest:0.0000} m/s after {solver.StepCount} steps, {solver.MeanIterations.density:0.0} density iterations a step");
            Assert.That(fastest, Is.LessThan(0.2));
        }

        // A block filled at a share of the rest spacing, in the middle of a tank; with gravity off only the solve moves it.
        static FluidScene Compressed(float share, float timeStep, bool adaptive)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.3f)), Settings = FluidSettings.Water(0.02f) };
            scene.Settings.Gravity = Vector3.Zero;
            scene.Settings.TimeStep = timeStep;
            scene.Settings.AdaptiveTimeStep = adaptive;
            var lattice = new FluidScene { Container = scene.Container, Jitter = 0.05f, Settings = FluidSettings.Water(share * 0.02f) };
            lattice.Blocks.Add(new FluidBlock(new Box(new Vector3(0.1f), new Vector3(0.2f))));
            scene.Particles.AddRange(ParticleLattice.Fill(lattice));
            return scene;
        }

        static double Fastest(ParticleState state) => state.Velocities.Take(state.Count).Max(v => Math.Sqrt(v.X * v.X + v.Y * v.Y + v.Z * v.Z));

        /// <summary>
        /// A block at half its rest spacing reads eight times rho0; packed that tight, the Jacobi operator's largest
        /// eigenvalue is 6.2 times the lattice's, and with the lattice's relaxation its first solve diverged: 80 m/s in the
        /// first 4 ms step, then NaN (the "block at half its rest spacing" hard case). Relaxed by rho0 / rho~ it expands.
        /// </summary>
        [Test]
        public void ABlockAtHalfItsSpacingExpandsCalmly()
        {
            FluidScene scene = Compressed(0.5f, 4e-3f, adaptive: true);
            using var solver = new FluidSolver(Device, scene);
            solver.Step(5);
            ParticleState state = solver.ReadState();
            FluidDiagnostics d = FluidDiagnostics.Measure(state, scene.Settings, scene.Container);
            TestContext.Progress.WriteLine($"half spacing: fastest {Fastest(state):0.000} m/s, mean compression {d.MeanCompression:0.000} after {solver.SimulatedTime * 1e3:0.#} ms");
            Assert.That(d.NanCount, Is.Zero);
            Assert.That(d.MeanCompression, Is.GreaterThan(4), "still far over rest density: the solve takes it back at its rate");
            Assert.That(Fastest(state), Is.LessThan(1));
        }

        /// <summary>
        /// The density solve takes compression back at most MAX_DECOMPRESSION_RATE per second, so the speeds it sets are
        /// about that rate times h whatever the step: a share per substep (0.1) set speeds of 0.1 h / dt, and in the
        /// 0.05 ms steps of a piston's impact threw its water at 15.7 m/s. A block at 0.9 of its spacing, fixed 0.05 ms steps.
        /// </summary>
        [Test]
        public void TheSolveDecompressesAtARateWhateverTheStep()
        {
            FluidScene scene = Compressed(0.9f, 5e-5f, adaptive: false);
            using var solver = new FluidSolver(Device, scene);
            solver.Step(20);
            ParticleState state = solver.ReadState();
            double bound = DfsphConstants.MaxDecompressionRate * scene.Settings.SmoothingRadius;
            TestContext.Progress.WriteLine($"0.9 spacing, 0.05 ms steps: fastest {Fastest(state):0.000} m/s against rate x h = {bound:0.###} m/s");
            Assert.That(Fastest(state), Is.LessThan(bound));
        }

        /// <summary>
        /// The closed form of the semi-iteration's weights (Golub & Varga 1961) is their recurrence: 1 for the plain rounds,
        /// then omega_2 = 2 / (2 - rho^2), omega_(k+1) = 4 / (4 - rho^2 omega_k), tending to 2 / (1 + sqrt(1 - rho^2)).
        /// </summary>
        [TestCase(0.5f, 0), TestCase(0.95f, 1), TestCase(0.99f, 3)]
        public void TheChebyshevWeightsFollowTheirRecurrence(float rho, int start)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.2f, 0.2f, 0.2f)), Jitter = 0, Settings = FluidSettings.Water(0.05f) };
            scene.Settings.Dfsph.ChebyshevRho = rho;
            scene.Settings.Dfsph.ChebyshevStart = start;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.1f, 0.1f, 0.1f))));
            var reference = new DfsphReference(scene);
            for (int round = 0; round <= start; round++)
                Assert.That(reference.ChebyshevWeight(round), Is.EqualTo(1), $"plain round {round}");
            double r2 = (double)rho * rho, omega = 2 / (2 - r2);
            for (int round = start + 1; round < start + 200; round++)
            {
                Assert.That(reference.ChebyshevWeight(round), Is.EqualTo(omega).Within(1e-6), $"round {round}");
                omega = 4 / (4 - r2 * omega);
            }
            Assert.That(omega, Is.EqualTo(2 / (1 + Math.Sqrt(1 - r2))).Within(1e-6));
        }

        /// <summary>
        /// What the semi-iteration buys, on the GPU: a 0.3 x 0.6 x 0.3 m pool at 5 cm from rest for 0.2 s takes at least a
        /// third fewer density rounds a step with the default rho than with plain Jacobi (0), and compresses no more.
        /// </summary>
        [Test]
        public void TheChebyshevSolveTakesFewerRounds()
        {
            (double rounds, double compression) Pool(float rho)
            {
                var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.3f, 0.9f, 0.3f)), Jitter = 0, Settings = FluidSettings.Water(0.05f) };
                scene.Settings.Dfsph.ChebyshevRho = rho;
                scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.3f, 0.6f, 0.3f))));
                using var solver = new FluidSolver(Device, scene);
                double worst = 0;
                while (solver.SimulatedTime < 0.2)
                {
                    solver.Step(5);
                    worst = Math.Max(worst, FluidDiagnostics.Measure(solver.ReadState(), solver.Settings, scene.Container).MeanCompression);
                }
                return (solver.MeanIterations.density, worst);
            }
            var plain = Pool(0);
            var chebyshev = Pool(new DfsphSettings().ChebyshevRho);
            TestContext.Progress.WriteLine($"density rounds a step: plain {plain.rounds:0.00}, Chebyshev {chebyshev.rounds:0.00}; worst mean compression {100 * plain.compression:0.###} %, {100 * chebyshev.compression:0.###} %");
            Assert.That(chebyshev.rounds, Is.LessThan(2.0 / 3 * plain.rounds));
            Assert.That(chebyshev.compression, Is.LessThanOrEqualTo(Math.Max(plain.compression, 1e-4)));
        }
    }
}
