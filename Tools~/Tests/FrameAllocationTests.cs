using System;
using System.Runtime;
using NUnit.Framework;
using Rill.Sph.Core;
using Unity.Jobs;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// A game calls FluidSolver.Advance every frame: once warm, the scheduler allocates nothing (a .NET allocation each
    /// frame becomes a garbage collection in Unity). Counted with the runtime's own allocation counter over frames whose
    /// device calls go nowhere, so only the core's own allocations count.
    /// </summary>
    public class FrameAllocationTests
    {
        [Test]
        public void AWarmFrameAllocatesNothing()
        {
            var device = new SilentDevice(Gpu.Device);
            var (scene, _) = FrameTests.EveryFeature();
            using var solver = new FluidSolver(device, scene);
            var impulses = new System.Numerics.Vector3[scene.Colliders.Count];
            var angular = new System.Numerics.Vector3[scene.Colliders.Count];
            device.Silent = true;
            // Warm: the pools of reports fill, the first plans are made.
            for (int f = 0; f < 10; f++)
                Frame(solver, impulses, angular);
            long before = GC.GetAllocatedBytesForCurrentThread();
            for (int f = 0; f < 20; f++)
                Frame(solver, impulses, angular);
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            Assert.That(allocated, Is.Zero, "bytes allocated by 20 warm frames");
        }

        /// <summary>
        /// The same frames on the CPU device, which runs them: the device's dispatches and readbacks, the scheduler and the
        /// jobs' Execute calls (on every thread) allocate nothing. The stand-in job system's own bytes (boxed jobs, safety
        /// records, the thread pool's tasks), which Unity's native scheduler does not allocate, are counted apart by the
        /// stand-in and left out. Inside a no-GC region: the stand-in's garbage brings a collection every few frames, and
        /// around a collection a few hundred bytes land outside the stand-in's count (seen on .NET 10, cause not found).
        /// </summary>
        [Test]
        public void AWarmFrameOnTheCpuDeviceAllocatesNothing()
        {
            using var device = new BurstComputeDevice();
            var (scene, _) = FrameTests.EveryFeature();
            using var solver = new FluidSolver(device, scene);
            var impulses = new System.Numerics.Vector3[scene.Colliders.Count];
            var angular = new System.Numerics.Vector3[scene.Colliders.Count];
            for (int f = 0; f < 10; f++)
                Frame(solver, impulses, angular);
            Assert.That(GC.TryStartNoGCRegion(200_000_000), "a no-GC region of 200 MB");
            long allocated, standIn, jobs, dispatches = device.Dispatches;
            try
            {
                Frame(solver, impulses, angular);
                long before = GC.GetAllocatedBytesForCurrentThread(), ownBefore = StandInAllocations.Own, jobsBefore = StandInAllocations.Jobs;
                for (int f = 0; f < 20; f++)
                    Frame(solver, impulses, angular);
                standIn = StandInAllocations.Own - ownBefore;
                allocated = GC.GetAllocatedBytesForCurrentThread() - before - standIn;
                jobs = StandInAllocations.Jobs - jobsBefore;
            }
            finally
            {
                if (GCSettings.LatencyMode == GCLatencyMode.NoGCRegion) GC.EndNoGCRegion();
            }
            TestContext.Progress.WriteLine($"20 warm frames, {device.Dispatches - dispatches} dispatches: {allocated} bytes by the device and the scheduler, " +
                                           $"{jobs} by the jobs, {standIn} by the stand-in job system (not counted)");
            Assert.That(allocated, Is.Zero, "bytes the device and the scheduler allocated in 20 warm frames");
            Assert.That(jobs, Is.Zero, "bytes the jobs' Execute calls allocated in 20 warm frames, on every thread");
        }

        static void Frame(FluidSolver solver, System.Numerics.Vector3[] impulses, System.Numerics.Vector3[] angular)
        {
            solver.RequestSummary();
            solver.Advance(1.0 / 60);
            solver.TakeReportedImpulses(impulses, angular);
            _ = solver.LatestReport;
        }

        /// <summary>
        /// The real device's shaders, bindings and group sizes; once Silent, dispatches, uploads and readbacks go nowhere and
        /// every readback has arrived (zeros), with nothing allocated for them.
        /// </summary>
        sealed class SilentDevice : IComputeDevice
        {
            readonly IComputeDevice device;
            public bool Silent;

            public SilentDevice(IComputeDevice device) => this.device = device;
            public string Name => device.Name;
            public IComputeShader LoadShader(string name) => new SilentShader(device.LoadShader(name), this);
            public IComputeBuffer CreateBuffer(ComputeBufferKind kind, int count, int stride) => new SilentBuffer(device.CreateBuffer(kind, count, stride), this);
            public void Dispose() { }

            sealed class SilentShader : IComputeShader
            {
                readonly IComputeShader shader;
                readonly SilentDevice owner;
                public SilentShader(IComputeShader shader, SilentDevice owner) { this.shader = shader; this.owner = owner; }
                public string Name => shader.Name;
                public int FindKernel(string name) => shader.FindKernel(name);
                public int GetThreadGroupSizeX(int kernel) => shader.GetThreadGroupSizeX(kernel);
                public void SetBuffer(int kernel, string name, IComputeBuffer buffer) => shader.SetBuffer(kernel, name, ((SilentBuffer)buffer).Inner);
                public void SetConstantBuffer(string name, IComputeBuffer buffer) => shader.SetConstantBuffer(name, ((SilentBuffer)buffer).Inner);
                public void SetInt(string name, int value) => shader.SetInt(name, value);
                public void Dispatch(int kernel, int x, int y, int z) { if (!owner.Silent) shader.Dispatch(kernel, x, y, z); }
                public void DispatchIndirect(int kernel, IComputeBuffer arguments, int offset) { if (!owner.Silent) shader.DispatchIndirect(kernel, ((SilentBuffer)arguments).Inner, offset); }
            }

            sealed class SilentBuffer : IComputeBuffer, IComputeReadback
            {
                public readonly IComputeBuffer Inner;
                readonly SilentDevice owner;
                public SilentBuffer(IComputeBuffer inner, SilentDevice owner) { Inner = inner; this.owner = owner; }
                public int Count => Inner.Count;
                public int Stride => Inner.Stride;
                public void SetData<T>(T[] data) where T : unmanaged { if (!owner.Silent) Inner.SetData(data); }
                public void GetData<T>(T[] data) where T : unmanaged => Inner.GetData(data);
                public void GetData<T>(T[] data, int first) where T : unmanaged => Inner.GetData(data, first);
                public IComputeReadback RequestRead(int count, int first) => owner.Silent ? this : Inner.RequestRead(count, first);
                public void Dispose() => Inner.Dispose();
                public bool Done => true;
                public bool HasError => false;
                void IComputeReadback.GetData<T>(T[] data) => Array.Clear(data, 0, data.Length);
            }
        }
    }
}
