using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;
using Rill.Sph.Core;
using Rill.Sph.Host.Vulkan;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The CPU as a compute device (Runtime/Burst/Device): its registry of kernel ports against the .compute files,
    /// and each port against the kernel on Vulkan, dispatch by dispatch, on the inputs a solver run gives it.
    /// </summary>
    public class CpuDeviceTests
    {
        /// <summary>The kernels without a CPU port yet; EveryKernelHasACpuPort waits for this list to empty.</summary>
        static readonly string[] NotYetPorted =
        {
            "ColliderForces.FinishColliderImpulses",
            "ColliderForces.SumColliderImpulses",
            "CountingSort.CountCells",
            "CountingSort.CountCellsDraining",
            "CountingSort.ListCellMembers",
            "CountingSort.ScanBlockSums",
            "CountingSort.ScatterParticles",
            "CountingSort.SumBlockSums",
            "CountingSort.WriteCellStarts",
            "Density.ComputeDensity",
            "Dfsph.ApplyDensityPressure",
            "Dfsph.ApplyDivergencePressure",
            "Dfsph.BeginDensitySolve",
            "Dfsph.BeginDivergenceSolve",
            "Dfsph.ComputeDensityAndFactor",
            "Dfsph.ComputeDensityResidual",
            "Dfsph.ComputeDivergenceResidual",
            "Dfsph.FinishDensityIteration",
            "Dfsph.FinishDivergenceIteration",
            "Dfsph.PredictVelocity",
            "Emitters.EmitParticles",
            "Emitters.PlanEmission",
            "Forces.AddPressureForces",
            "Integrate.Advect",
            "Integrate.Integrate",
            "Integrate.IntegrateAdaptive",
            "Integrate.MoveColliders",
            "Integrate.MoveCollidersAdaptive",
            "NeighbourGrid.ComputeCellKeys",
            "NeighbourGrid.ComputeCellKeysDraining",
            "NeighbourGrid.FindCellStarts",
            "NeighbourGrid.ReorderParticles",
            "NeighbourGrid.SortPairs",
            "NeighbourList.ListNeighbours",
            "NeighbourStats.CountListedNeighbours",
            "NeighbourStats.CountNeighbours",
            "Statistics.FinishStatistics",
            "Statistics.ReduceStatistics",
            "TimeStep.ChooseTimeStep",
            "TimeStep.ReduceMotion",
            "Viscosity.AddLaplacianViscosity",
            "Viscosity.AddViscosity",
            "Wcsph.AddPressureForces",
            "Wcsph.ComputeDensity",
        };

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
        public void TheListOfKernelsNotYetPortedIsExact()
        {
            var ported = new HashSet<string>(BurstKernels.All.Select(k => $"{k.shader}.{k.kernel}"));
            var missing = AllKernels().Select(k => $"{k.shader}.{k.kernel}").Where(k => !ported.Contains(k)).ToList();
            Assert.That(missing, Is.EquivalentTo(NotYetPorted));
        }

        [Test, Ignore("kernels without a CPU port: see NotYetPorted")]
        public void EveryKernelHasACpuPort() => Assert.That(NotYetPorted, Is.Empty);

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

        [Test]
        public void EachPortedKernelMatchesVulkanOnTheSameInputs()
        {
            using var cpu = new BurstComputeDevice();
            var lockstep = new LockstepDevice(Gpu.Device, cpu);
            using (var solver = new FluidSolver(lockstep, Tank()))
            {
                solver.Step(3);
                solver.Advance(1 / 60.0);
                solver.ReadState();
            }
            foreach (var (kernel, d) in lockstep.Differences.OrderBy(k => k.Key, StringComparer.Ordinal))
                TestContext.Progress.WriteLine($"{kernel,-40} {d.Dispatches,4} dispatches, largest difference {d.Largest:0.###e+0} ({d.Where})");
            TestContext.Progress.WriteLine($"not ported, run on Vulkan only: {string.Join(", ", lockstep.Unported)}");
            Assert.That(lockstep.Differences, Is.Not.Empty);
            foreach (var (kernel, d) in lockstep.Differences)
                Assert.That(d.Largest, Is.LessThanOrEqualTo(1e-5), $"{kernel}: {d.Where}");
        }
    }
}
