using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Rill.Sph.Core;
using Rill.Sph.Host.Vulkan;
using Rill.Sph.Kernels;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The CPU as a compute device (Runtime/Burst/Device): its registry of kernel ports against the .compute files,
    /// and each port against the kernel on Vulkan, dispatch by dispatch, on the inputs a solver run gives it.
    /// </summary>
    public class CpuDeviceTests
    {
        static IEnumerable<(string shader, string kernel)> AllKernels()
        {
            string root = Path.Combine(PackageRoot.Path, "Runtime", "Shaders");
            foreach (string path in Directory.GetFiles(root, "*.compute", SearchOption.AllDirectories).OrderBy(p => p, StringComparer.Ordinal))
                foreach (KernelDeclaration kernel in ShaderCompiler.ParseKernels(File.ReadAllText(path)))
                    yield return (Path.GetFileNameWithoutExtension(path), kernel.Name);
        }

        [Test]
        public void EveryPortIsOfAKernelWithItsThreadGroupSize()
        {
            var kernels = new HashSet<(string, string)>(AllKernels());
            foreach (var (shader, kernel, threads) in BurstKernels.All)
            {
                Assert.That(kernels, Does.Contain((shader, kernel)), $"{shader}.{kernel} is registered but no .compute declares it");
                IComputeShader gpu = Gpu.Device.LoadShader(shader);
                Assert.That(threads, Is.EqualTo(gpu.GetThreadGroupSizeX(gpu.FindKernel(kernel))), $"numthreads.x of {shader}.{kernel}");
            }
        }

        [Test]
        public void EveryKernelHasACpuPort()
        {
            var ported = new HashSet<string>(BurstKernels.All.Select(k => $"{k.shader}.{k.kernel}"));
            var all = AllKernels().Select(k => $"{k.shader}.{k.kernel}").ToList();
            Assert.That(all, Has.Count.GreaterThanOrEqualTo(50), "the .compute files' kernels");
            Assert.That(all.Where(k => !ported.Contains(k)), Is.Empty, "kernels without a CPU port (Runtime/Burst/Device/BurstKernels.cs)");
        }

        [Test]
        public void AMissingShaderOrKernelIsNamed()
        {
            using var device = new BurstComputeDevice();
            var shader = Assert.Throws<ArgumentException>(() => device.LoadShader("NoSuchShader"));
            Assert.That(shader.Message, Does.Contain("NoSuchShader.compute"));
            IComputeShader frame = device.LoadShader("Frame");
            var kernel = Assert.Throws<ArgumentException>(() => frame.FindKernel("NoSuchKernel"));
            Assert.That(kernel.Message, Does.Contain("Frame.compute").And.Contain("NoSuchKernel"));
        }

        [Test]
        public void ABufferTheKernelDeclaresMustBeBound()
        {
            using var device = new BurstComputeDevice();
            IComputeShader frame = device.LoadShader("Frame");
            int kernel = frame.FindKernel("OpenArguments");
            using IComputeBuffer live = device.CreateBuffer(ComputeBufferKind.Structured, 1, 4);
            frame.SetBuffer(kernel, "LiveCount", live);
            var e = Assert.Throws<InvalidOperationException>(() => frame.Dispatch(kernel, 1, 1, 1));
            Assert.That(e.Message, Does.Contain("Frame.OpenArguments").And.Contain("ArgumentRules"));
        }

        /// <summary>A small Dfsph tank, water's defaults (adaptive step, viscosity, the walls).</summary>
        static FluidScene Tank()
        {
            var scene = new FluidScene { Container = new Box(System.Numerics.Vector3.Zero, new System.Numerics.Vector3(0.2f, 0.2f, 0.12f)), Jitter = 0.1f, Seed = 7 };
            scene.Settings = FluidSettings.Water(0.02f);
            scene.Blocks.Add(new FluidBlock(new Box(System.Numerics.Vector3.Zero, new System.Numerics.Vector3(0.1f, 0.16f, 0.12f)), new System.Numerics.Vector3(0.5f, -0.3f, 0)));
            return scene;
        }

        /// <summary>Scenes that between them dispatch every ported kernel.</summary>
        public static IEnumerable<TestCaseData> Scenes()
        {
            yield return new TestCaseData("dfsph", (Func<FluidScene>)Tank).SetName("{m}(dfsph tank)");
            yield return new TestCaseData("dfsph colliders", (Func<FluidScene>)(() =>
            {
                FluidScene scene = Tank();
                var tilt = System.Numerics.Quaternion.CreateFromAxisAngle(System.Numerics.Vector3.UnitZ, 0.3f);
                scene.Colliders.Add(FluidCollider.Sphere(new System.Numerics.Vector3(0.05f, 0.03f, 0.06f), 0.03f).Moving(new System.Numerics.Vector3(0.2f, 0, 0)).Reporting());
                scene.Colliders.Add(FluidCollider.Box(new System.Numerics.Vector3(0.14f, 0.04f, 0.06f), new System.Numerics.Vector3(0.02f, 0.03f, 0.03f), tilt).Reporting());
                scene.Colliders.Add(FluidCollider.Capsule(new System.Numerics.Vector3(0.08f, 0.1f, 0.06f), 0.015f, 0.02f, tilt));
                var field = SignedDistanceField.FromFunction(p => p.Length - 0.025, new System.Numerics.Vector3(0.03f, 0.03f, 0.03f), 0.005f);
                scene.Colliders.Add(FluidCollider.Mesh(new System.Numerics.Vector3(0.15f, 0.12f, 0.06f), System.Numerics.Quaternion.Identity, field));
                return scene;
            })).SetName("{m}(dfsph, sphere, box, capsule and mesh colliders)");
            yield return new TestCaseData("wcsph colliders", (Func<FluidScene>)(() =>
            {
                FluidScene scene = Tank();
                scene.Settings.Method = PressureMethod.Wcsph;
                scene.Colliders.Add(FluidCollider.Box(new System.Numerics.Vector3(0.14f, 0.04f, 0.06f), new System.Numerics.Vector3(0.02f, 0.03f, 0.03f)));
                return scene;
            })).SetName("{m}(wcsph, a box collider)");
            yield return new TestCaseData("wcsph bitonic, no list", (Func<FluidScene>)(() =>
            {
                FluidScene scene = Tank();
                scene.Settings.Method = PressureMethod.Wcsph;
                return scene;
            })).SetName("{m}(wcsph, bitonic sort, no neighbour list)");
            yield return new TestCaseData("wcsph fixed step, bitonic drains, over a million cells", (Func<FluidScene>)(() =>
            {
                // Past CELLS_PER_RUN SCAN_ITEMS = 524,288 cells the counting sort scans a further level (SumBlockSums).
                var scene = new FluidScene { Container = new Box(System.Numerics.Vector3.Zero, new System.Numerics.Vector3(1.0f, 0.5f, 0.5f)), Jitter = 0.1f, Seed = 3 };
                scene.Settings = FluidSettings.Water(0.005f);
                scene.Settings.Method = PressureMethod.Wcsph;
                scene.Settings.AdaptiveTimeStep = false;
                scene.Settings.TimeStep = 1e-4f;
                scene.Blocks.Add(new FluidBlock(new Box(System.Numerics.Vector3.Zero, new System.Numerics.Vector3(0.04f, 0.05f, 0.04f))));
                scene.Colliders.Add(FluidCollider.Sphere(new System.Numerics.Vector3(0.06f, 0.02f, 0.02f), 0.015f).Moving(new System.Numerics.Vector3(-0.3f, 0, 0)));
                scene.Drains.Add(Drain.Sphere(new System.Numerics.Vector3(0.0f, 0.0f, 0.0f), 0.012f));
                return scene;
            })).SetName("{m}(wcsph, fixed step, moving collider, drains, over a million cells)");
            yield return new TestCaseData("muller2003 emitters drains", (Func<FluidScene>)(() =>
            {
                FluidScene scene = Tank();
                scene.Settings = FluidSettings.Seed2003();
                scene.Settings.ParticleSpacing = 0.02f;
                scene.Settings.SmoothingRadius = 0.034f;
                scene.Settings.TimeStep = (float)Math.Min(scene.Settings.TimeStep, 0.9 * scene.Settings.StableTimeStep);
                scene.Emitters.Add(Emitter.Box(new System.Numerics.Vector3(0.15f, 0.15f, 0.06f), new System.Numerics.Vector3(0.04f, 0.04f, 0.04f), new System.Numerics.Vector3(0, -0.5f, 0), 250f, 0));
                scene.Drains.Add(Drain.Sphere(new System.Numerics.Vector3(0.02f, 0.02f, 0.02f), 0.03f));
                scene.Colliders.Add(FluidCollider.Box(new System.Numerics.Vector3(0.16f, 0.03f, 0.06f), new System.Numerics.Vector3(0.02f, 0.02f, 0.02f)).Moving(new System.Numerics.Vector3(-0.4f, 0, 0)));
                scene.Capacity = 600;
                return scene;
            })).SetName("{m}(muller2003, emitters, drains and a moving collider)");
        }

        // Every output within 1e-5 of its buffer's largest magnitude, but two that amplify the last bits of a density (the
        // same operations in the same order on both devices; lavapipe may fuse multiply-adds): the density solve's
        // corrections are rho / rho0 + dt rate - 1, about 1e-3 where the lattice is nearly at rest, and Wcsph's Tait
        // pressure is B ((rho / rho0)^7 - 1), seven times the density's rounding over a ratio near 1.
        static readonly Dictionary<string, double> Amplifying = new Dictionary<string, double>
        {
            ["Dfsph.ComputeDensityResidual"] = 1e-4,
            ["Wcsph.ComputeDensity"] = 1e-4,
        };

        [TestCaseSource(nameof(Scenes))]
        public void EachPortedKernelMatchesVulkanOnTheSameInputs(string name, Func<FluidScene> make)
        {
            using var cpu = new BurstComputeDevice();
            var lockstep = new LockstepDevice(Gpu.Device, cpu);
            FluidScene scene = make();
            using (var solver = new FluidSolver(lockstep, scene))
            {
                solver.ListNeighbours = !name.Contains("no list");
                // Frames of a few substeps: each dispatch copies every buffer it binds, twice.
                solver.MaxSubstepsPerFrame = 4;
                solver.Step(3);
                // The counting sort's substeps, then the bitonic sort's.
                if (name.Contains("bitonic")) solver.ApplySettings(WithSort(solver.Settings, NeighbourSort.Bitonic));
                solver.RequestSummary();
                solver.Advance(1 / 60.0);
                solver.Advance(1 / 60.0);
                solver.ReadState();
                solver.CountNeighbours();
                solver.CountListedNeighbours();
                using IComputeBuffer draw = lockstep.CreateBuffer(ComputeBufferKind.IndirectArguments, 1, 20);
                solver.WriteDrawArguments(draw, 0, 24);
                solver.Synchronize();
            }
            foreach (var (kernel, d) in lockstep.Differences.OrderBy(k => k.Key, StringComparer.Ordinal))
                TestContext.Progress.WriteLine($"{kernel,-40} {d.Dispatches,4} dispatches, largest difference {d.Largest:0.###e+0} {d.Where}");
            Assert.That(lockstep.Unported, Is.Empty, "kernels without a CPU port");
            Assert.That(lockstep.Differences, Is.Not.Empty);
            foreach (var (kernel, d) in lockstep.Differences)
                Assert.That(d.Largest, Is.LessThanOrEqualTo(Amplifying.TryGetValue(kernel, out double tolerance) ? tolerance : 1e-5), $"{kernel}: {d.Where}");
        }

        static FluidSettings WithSort(FluidSettings settings, NeighbourSort sort)
        {
            settings.Sort = sort;
            return settings;
        }

        // One substep and several: every particle's state on the CPU device within 1e-5 of Vulkan's, each quantity
        // relative to its largest magnitude in the scene (positions to the box). The pressure is the sum of a solve's
        // corrections, which carry the amplified rounding of EachPortedKernelMatchesVulkanOnTheSameInputs into the next
        // substeps' warm starts: 1e-5 after one substep, 1e-4 after several.
        [TestCase(1, 1e-5)]
        [TestCase(6, 1e-4)]
        public void TheSolverOnTheCpuMatchesVulkan(int substeps, double pressureTolerance)
        {
            FluidScene scene = Tank();
            using var cpu = new BurstComputeDevice();
            using var onCpu = new FluidSolver(cpu, scene);
            using var onGpu = new FluidSolver(Gpu.Device, scene);
            onCpu.Step(substeps);
            onGpu.Step(substeps);
            ParticleState c = onCpu.ReadState(), g = onGpu.ReadState();
            Assert.That(c.Ids, Is.EqualTo(g.Ids));
            Assert.That(onCpu.SimulatedTime, Is.EqualTo(onGpu.SimulatedTime).Within(1e-5 * onGpu.SimulatedTime));
            Assert.That(onCpu.LastIterations.Density, Is.EqualTo(onGpu.LastIterations.Density), "density iterations");
            Assert.That(onCpu.LastIterations.Divergence, Is.EqualTo(onGpu.LastIterations.Divergence), "divergence iterations");
            double box = scene.Container.Size.Length();
            double position = Largest(g.Positions, c.Positions, (a, b) => new System.Numerics.Vector3(a.X - b.X, a.Y - b.Y, a.Z - b.Z).Length()) / box;
            double speed = g.Velocities.Max(v => new System.Numerics.Vector3(v.X, v.Y, v.Z).Length());
            double velocity = Largest(g.Velocities, c.Velocities, (a, b) => new System.Numerics.Vector3(a.X - b.X, a.Y - b.Y, a.Z - b.Z).Length()) / speed;
            double density = Largest(g.Densities, c.Densities, (a, b) => Math.Abs(a - b)) / g.Densities.Max();
            double pressure = Largest(g.Pressures, c.Pressures, (a, b) => Math.Abs(a - b)) / Math.Max(g.Pressures.Max(Math.Abs), 1e-30);
            TestContext.Progress.WriteLine($"{substeps} substeps, {c.Count} particles, CPU against Vulkan: position {position:0.##e+0} of the box, velocity {velocity:0.##e+0} of {speed:0.###} m/s, density {density:0.##e+0}, pressure {pressure:0.##e+0}");
            Assert.That(speed, Is.GreaterThan(0.1), "the scene moves");
            Assert.That(position, Is.LessThanOrEqualTo(1e-5));
            Assert.That(velocity, Is.LessThanOrEqualTo(1e-5));
            Assert.That(density, Is.LessThanOrEqualTo(1e-5));
            Assert.That(pressure, Is.LessThanOrEqualTo(pressureTolerance));
        }

        // 9.81 m/s^2: the sound-speed and velocity limit sets the step; 3e4 m/s^2: the acceleration limit does.
        [TestCase(-9.81f, 20)]
        [TestCase(-3e4f, 5)]
        public void TheAdaptiveClockMatchesVulkan(float gravity, int substeps)
        {
            FluidScene scene = TestScenes.SettlingBlock();
            scene.Settings.AdaptiveTimeStep = true;
            scene.Settings.Gravity = new System.Numerics.Vector3(0, gravity, 0);
            using var cpu = new BurstComputeDevice();
            using var onCpu = new FluidSolver(cpu, scene);
            using var onGpu = new FluidSolver(Gpu.Device, scene);
            onCpu.Step(substeps);
            onGpu.Step(substeps);
            TestContext.Progress.WriteLine($"{substeps} adaptive substeps at g = {gravity} m/s^2: CPU {onCpu.SimulatedTime * 1e3:0.000000} ms, Vulkan {onGpu.SimulatedTime * 1e3:0.000000} ms");
            Assert.That(onGpu.SimulatedTime, Is.LessThan(substeps * scene.Settings.TimeStep * 0.999), "the scene should make the adaptive step shorter than the fixed one");
            Assert.That(onCpu.SimulatedTime, Is.EqualTo(onGpu.SimulatedTime).Within(1e-5 * onGpu.SimulatedTime));
        }

        [Test]
        public void DfsphTakesTheVulkanSolversStepsAndIterations()
        {
            // BurstSolverTests' falling block thrown down and sideways at 2.9 m/s: the CFL condition shortens the steps from
            // the start, and the landing brings in the wall terms and the clamp.
            FluidScene scene = TestScenes.SettlingBlock();
            scene.Settings = FluidSettings.Water();
            scene.Blocks[0] = new FluidBlock(new Box(new System.Numerics.Vector3(0.02f, 0.04f, 0.02f), new System.Numerics.Vector3(0.18f, 0.2f, 0.18f)), new System.Numerics.Vector3(1.5f, -2.5f, 0));
            using var cpu = new BurstComputeDevice();
            using var onCpu = new FluidSolver(cpu, scene);
            using var onGpu = new FluidSolver(Gpu.Device, scene);
            const int steps = 40;
            for (int step = 0; step < steps; step++)
            {
                onCpu.Step();
                onGpu.Step();
                Assert.That(onCpu.LastIterations.Density, Is.EqualTo(onGpu.LastIterations.Density), $"density iterations, step {step}");
                Assert.That(onCpu.LastIterations.Divergence, Is.EqualTo(onGpu.LastIterations.Divergence), $"divergence iterations, step {step}");
            }
            ParticleState c = onCpu.ReadState(), g = onGpu.ReadState();
            double gap = Largest(g.Positions, c.Positions, (a, b) => new System.Numerics.Vector3(a.X - b.X, a.Y - b.Y, a.Z - b.Z).Length());
            double worstPressure = Largest(g.Pressures, c.Pressures, (a, b) => Math.Abs(a - b)), maxPressure = g.Pressures.Max();
            double h = scene.Settings.SmoothingRadius;
            (long penetrations, long spray) cpuCatches = onCpu.ClampCatches, gpuCatches = onGpu.ClampCatches;
            TestContext.Progress.WriteLine($"Dfsph, {c.Count} particles, {steps} steps: CPU {onCpu.SimulatedTime:0.000000} s, Vulkan {onGpu.SimulatedTime:0.000000} s; " +
                $"positions within {gap / h:E2} h, pressures within {worstPressure / maxPressure:E2} of the largest; " +
                $"clamp catches {cpuCatches}/{gpuCatches}");
            Assert.That(onGpu.SimulatedTime, Is.LessThan(steps * scene.Settings.TimeStep * 0.999), "the CFL condition should have shortened some steps");
            // 40 steps of a clock that follows the fastest particle: the last bits of a speed (1e-6 of it between the
            // devices) move each dt by as much, and the landing's steps sum them to 1.2e-5 of the time.
            Assert.That(onCpu.SimulatedTime, Is.EqualTo(onGpu.SimulatedTime).Within(5e-5 * onGpu.SimulatedTime));
            Assert.That(gap, Is.LessThanOrEqualTo(1e-3 * h));
            // A projected solve's pressure jumps where a particle joins or leaves the active set: 6.8e-3 of the largest at
            // one particle after the landing (2.2e-4 while the decompression was a rate alone), the iterations equal throughout.
            Assert.That(worstPressure, Is.LessThanOrEqualTo(1e-2 * maxPressure));
            Assert.That(cpuCatches.penetrations, Is.EqualTo(gpuCatches.penetrations).Within(0.02 * gpuCatches.penetrations + 1));
            Assert.That(cpuCatches.spray, Is.EqualTo(gpuCatches.spray).Within(0.02 * gpuCatches.spray + 1));
        }

        // The constants the ports keep apart from the cbuffers must be the shaders' #defines.
        [TestCase("Runtime/Shaders/Methods/Dfsph/Dfsph.compute", "WARM_START_SLACK", Dfsph.WarmStartSlack)]
        [TestCase("Runtime/Shaders/Methods/Dfsph/Dfsph.compute", "DIVERGENCE_SOLVE", Dfsph.DivergenceSolve)]
        [TestCase("Runtime/Shaders/Methods/Dfsph/Dfsph.compute", "DENSITY_SOLVE", Dfsph.DensitySolve)]
        [TestCase("Runtime/Shaders/Time/Integrate.compute", "SPRAY_DENSITY", Integrate.SprayDensity)]
        [TestCase("Runtime/Shaders/Boundaries/ContainerWalls.hlsl", "CONTACT_VOLUME", Kernels.BoundarySum.ContactVolume)]
        [TestCase("Runtime/Shaders/Boundaries/Colliders.hlsl", "MAX_COLLIDERS", FluidCollider.MaxColliders)]
        public void ThePortsConstantsAreTheShadersDefines(string shader, string define, float value)
        {
            string source = File.ReadAllText(Path.Combine(PackageRoot.Path, shader));
            Match m = Regex.Match(source, $@"^#define\s+{define}\s+([-+0-9.eE]+)u?\s*(//.*)?$", RegexOptions.Multiline);
            Assert.That(m.Success, $"{shader} defines {define} as a number");
            Assert.That(value, Is.EqualTo(float.Parse(m.Groups[1].Value, System.Globalization.CultureInfo.InvariantCulture)), $"{define} of {shader}");
        }

        static double Largest<T>(T[] a, T[] b, Func<T, T, double> difference)
        {
            double largest = 0;
            for (int i = 0; i < a.Length; i++)
                largest = Math.Max(largest, difference(a[i], b[i]));
            return largest;
        }
    }
}
