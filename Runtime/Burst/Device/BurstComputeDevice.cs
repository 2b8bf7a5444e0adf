using System;
using System.Collections.Generic;
using Rill.Sph.Core;
using Unity.Jobs;

namespace Rill.Sph
{
    /// <summary>
    /// The CPU as an IComputeDevice: each kernel of Runtime/Shaders is a job registered under its
    /// #pragma kernel name (BurstKernels), each buffer a NativeArray of bytes that a dispatch binds to the
    /// job's fields of the same names, reinterpreted as their element type. Every dispatch is chained on
    /// the one before it, as a GPU queue runs them; reads complete the chain. FluidSolver then runs on the
    /// CPU unchanged, where no compute shaders are (WebGL, -nographics).
    /// </summary>
    public sealed class BurstComputeDevice : IComputeDevice
    {
        JobHandle queue;
        bool disposed;
        // Readbacks their readers are done with, for the next requests.
        readonly Stack<BurstReadback> spareReadbacks = new Stack<BurstReadback>();

        public string Name => $"CPU ({Environment.ProcessorCount} threads, Unity jobs)";

        /// <summary>Dispatches scheduled since the device opened, indirect ones included.</summary>
        public long Dispatches { get; private set; }

        public IComputeShader LoadShader(string name)
        {
            ThrowIfDisposed();
            return new BurstComputeShader(this, name, BurstKernels.Of(name));
        }

        public IComputeBuffer CreateBuffer(ComputeBufferKind kind, int count, int stride)
        {
            ThrowIfDisposed();
            if (count <= 0) throw new ArgumentOutOfRangeException(nameof(count), count, "a buffer needs at least one element");
            if (stride <= 0 || stride % 4 != 0) throw new ArgumentOutOfRangeException(nameof(stride), stride, "a positive multiple of 4 bytes");
            if ((long)count * stride > int.MaxValue)
                throw new ArgumentOutOfRangeException(nameof(count), count, $"count x stride ({stride}) must stay below 2^31 bytes");
            return new BurstComputeBuffer(this, kind, count, stride);
        }

        /// <summary>Runs every job scheduled so far: what a GPU's fence wait is to its queue.</summary>
        public void Finish()
        {
            queue.Complete();
            queue = default;
        }

        /// <summary>The last job dispatched, which the next one runs after.</summary>
        internal JobHandle Queue => queue;

        internal void Enqueue(JobHandle dispatched)
        {
            queue = dispatched;
            Dispatches++;
        }

        internal BurstReadback RentReadback(int bytes)
        {
            BurstReadback read = spareReadbacks.Count > 0 ? spareReadbacks.Pop() : new BurstReadback(this);
            read.Open(bytes);
            return read;
        }

        internal void GiveBack(BurstReadback read) => spareReadbacks.Push(read);

        void ThrowIfDisposed()
        {
            if (disposed) throw new ObjectDisposedException(nameof(BurstComputeDevice));
        }

        public void Dispose()
        {
            if (disposed) return;
            Finish();
            disposed = true;
        }
    }
}
