using System;
using System.Runtime.InteropServices;
using Rill.Sph.Core;
using Unity.Collections;

namespace Rill.Sph
{
    /// <summary>A buffer of BurstComputeDevice: zeroed bytes that each kernel sees as its own element type.</summary>
    sealed class BurstComputeBuffer : IComputeBuffer
    {
        readonly BurstComputeDevice device;
        NativeArray<byte> bytes;

        public BurstComputeBuffer(BurstComputeDevice device, ComputeBufferKind kind, int count, int stride)
        {
            this.device = device;
            Kind = kind;
            Count = count;
            Stride = stride;
            bytes = new NativeArray<byte>(count * stride, Allocator.Persistent);
        }

        public ComputeBufferKind Kind { get; }
        public int Count { get; }
        public int Stride { get; }

        /// <summary>The bytes, for a dispatch to reinterpret; throws once disposed.</summary>
        internal NativeArray<byte> Bytes
        {
            get
            {
                if (!bytes.IsCreated) throw new ObjectDisposedException($"a {Kind} buffer of {Count} x {Stride} bytes");
                return bytes;
            }
        }

        public void SetData<T>(T[] data) where T : unmanaged
        {
            NativeArray<T> view = View<T>(data.Length, 0);
            device.Finish();
            NativeArray<T>.Copy(data, 0, view, 0, data.Length);
        }

        public void GetData<T>(T[] data) where T : unmanaged => GetData(data, 0);

        public void GetData<T>(T[] data, int first) where T : unmanaged
        {
            NativeArray<T> view = View<T>(data.Length, first);
            device.Finish();
            NativeArray<T>.Copy(view, first, data, 0, data.Length);
        }

        public IComputeReadback RequestRead(int count, int first)
        {
            if (count <= 0 || first < 0 || (long)(first + count) * Stride > Bytes.Length)
                throw new ArgumentOutOfRangeException(nameof(count), $"elements [{first}, {first + count}) of a buffer of {Count}");
            device.Finish();
            BurstReadback read = device.RentReadback(count * Stride);
            NativeArray<byte>.Copy(Bytes, first * Stride, read.Bytes, 0, count * Stride);
            return read;
        }

        NativeArray<T> View<T>(int length, int first) where T : unmanaged
        {
            int size = BurstBinding.SizeOf(typeof(T));
            if (Bytes.Length % size != 0)
                throw new ArgumentException($"{typeof(T).Name} ({size} bytes) does not tile a buffer of {Count} x {Stride} bytes");
            NativeArray<T> view = Bytes.Reinterpret<T>(1);
            if (first < 0 || length < 0 || first + length > view.Length)
                throw new ArgumentOutOfRangeException(nameof(length), $"{typeof(T).Name} elements [{first}, {first + length}) of a buffer holding {view.Length}");
            return view;
        }

        public void Dispose()
        {
            if (!bytes.IsCreated) return;
            device.Finish();
            bytes.Dispose();
            bytes = default;
        }
    }

    /// <summary>
    /// A readback of the CPU device: the copy is made when it is asked for, after the work before it. It is read once:
    /// GetData gives it back to the device, whose next RequestRead may hand it out again (a frame's reads allocate nothing).
    /// </summary>
    sealed class BurstReadback : IComputeReadback
    {
        readonly BurstComputeDevice device;
        int length;
        bool read;

        public BurstReadback(BurstComputeDevice device) => this.device = device;

        /// <summary>Room for the bytes of the read, kept from one use of the object to the next.</summary>
        internal byte[] Bytes { get; private set; } = new byte[0];

        /// <summary>Starts the object over for a read of length bytes.</summary>
        internal void Open(int bytes)
        {
            if (Bytes.Length < bytes) Bytes = new byte[bytes];
            length = bytes;
            read = false;
        }

        public bool Done => true;
        public bool HasError => false;

        /// <summary>As much of data as the bytes read fill, as AsyncGPUReadbackRequest.GetData's view of them.</summary>
        public void GetData<T>(T[] data) where T : unmanaged
        {
            if (read) throw new InvalidOperationException("a readback of the CPU device is read once: its GetData gave it back to the device");
            Span<T> arrived = MemoryMarshal.Cast<byte, T>(Bytes.AsSpan(0, length));
            arrived.Slice(0, Math.Min(arrived.Length, data.Length)).CopyTo(data);
            read = true;
            device.GiveBack(this);
        }
    }
}
