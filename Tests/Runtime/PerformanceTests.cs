using NUnit.Framework;
using Rill.Sph.Core;
using Unity.PerformanceTesting;

namespace Rill.Sph.Tests
{
    /// <summary>Milliseconds per substep of the dam break, per backend and particle count. Reports time; asserts nothing about it.</summary>
    public class PerformanceTests
    {
        [Test, Performance]
        public void BurstStep([Values(2048, 8192, 16384)] int particles)
        {
            using var device = new BurstComputeDevice();
            using var solver = new FluidSolver(device, TestScenes.DamBreak(particles));
            // Step completes its jobs, so each sample is the CPU's time for the substep.
            Measure.Method(() => solver.Step())
                .WarmupCount(5)
                .MeasurementCount(20)
                .SampleGroup(new SampleGroup($"Burst step, {solver.ParticleCount} particles", SampleUnit.Millisecond))
                .Run();
        }

        [Test, Performance]
        public void BurstFrame([Values(2048, 16384)] int particles)
        {
            using var device = new BurstComputeDevice();
            using var solver = new FluidSolver(device, TestScenes.DamBreak(particles));
            // A 60 Hz frame as the Burst backend runs it; the wait ends when its last job has run.
            Measure.Method(() => { solver.Advance(1.0 / 60); solver.Synchronize(); })
                .WarmupCount(5)
                .MeasurementCount(20)
                .SampleGroup(new SampleGroup($"Burst frame of 1/60 s, {solver.ParticleCount} particles", SampleUnit.Millisecond))
                .Run();
        }

        [Test, Performance, Category("GPU")]
        public void ComputeShaderStep([Values(16384, 32768, 65536)] int particles)
        {
            if (!UnityEngine.SystemInfo.supportsComputeShaders)
                Assert.Ignore("This platform has no compute shaders.");
            using var device = new UnityComputeDevice(TestScenes.PackageShaders());
            using var solver = new FluidSolver(device, TestScenes.DamBreak(particles));
            // Step waits for its substep, so each sample is the GPU's time, not the submit's.
            Measure.Method(() => solver.Step())
                .WarmupCount(5)
                .MeasurementCount(20)
                .SampleGroup(new SampleGroup($"GPU step, {solver.ParticleCount} particles", SampleUnit.Millisecond))
                .Run();
        }

        [Test, Performance, Category("GPU")]
        public void ComputeShaderFrame([Values(16384, 65536)] int particles)
        {
            if (!UnityEngine.SystemInfo.supportsComputeShaders)
                Assert.Ignore("This platform has no compute shaders.");
            using var device = new UnityComputeDevice(TestScenes.PackageShaders());
            using var solver = new FluidSolver(device, TestScenes.DamBreak(particles));
            // A 60 Hz frame, then a wait for it: the frame's GPU time, with its recording.
            Measure.Method(() => { solver.Advance(1.0 / 60); solver.Synchronize(); })
                .WarmupCount(5)
                .MeasurementCount(20)
                .SampleGroup(new SampleGroup($"GPU frame of 1/60 s, {solver.ParticleCount} particles", SampleUnit.Millisecond))
                .Run();
        }
    }
}
