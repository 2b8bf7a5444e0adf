// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Collections.NativeArray_1.html
using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace Unity.Collections
{
    /// <summary>
    /// A managed array behind Unity's NativeArray API, with the checks Unity's editor makes
    /// (ENABLE_UNITY_COLLECTIONS_CHECKS): every copy of the struct shares one allocation, so a
    /// dispose through any copy makes the others throw ObjectDisposedException, and each copy a job
    /// holds knows its declared access and, in a parallel-for job, the only indices it may write.
    /// </summary>
    public struct NativeArray<T> : IDisposable, IJobContainer where T : struct
    {
        Allocation items;
        int length;
        ContainerSafety safety;
        JobAccess access;
        string job;
        int minIndex, maxIndex;

        public NativeArray(int length, Allocator allocator, NativeArrayOptions options = NativeArrayOptions.ClearMemory)
        {
            if (allocator <= Allocator.None)
                throw new ArgumentException($"allocator is {allocator}: it must be Temp, TempJob or Persistent", nameof(allocator));
            if (length < 0)
                throw new ArgumentOutOfRangeException(nameof(length), length, "Length must be >= 0");
            if (RuntimeHelpers.IsReferenceOrContainsReferences<T>())
                throw new InvalidOperationException($"{typeof(T)} used in NativeArray<{typeof(T)}> must be unmanaged (contain no managed types).");
            // Managed arrays start zeroed, so UninitializedMemory reads zeros here, where Unity gives
            // whatever the memory held: code that relies on either is wrong in Unity.
            items = new Allocation((long)length * ElementSize);
            this.length = length;
            safety = new ContainerSafety(typeof(NativeArray<T>).ToString(), allocator);
            access = JobAccess.MainThread;
            job = null;
            minIndex = 0;
            maxIndex = length - 1;
        }

        public int Length => items == null ? 0 : length;

        public bool IsCreated => items != null;

        static readonly int ElementSize = MemoryMarshal.AsBytes(new Span<T>(new T[1])).Length;

        // NativeArray_1.Reinterpret.html: a view of the same memory as U, which must tile it exactly.
        public NativeArray<U> Reinterpret<U>(int expectedTypeSize) where U : struct
        {
            if (expectedTypeSize != ElementSize)
                throw new InvalidOperationException($"Type {typeof(T)} was expected to be {expectedTypeSize} but is {ElementSize} bytes");
            long bytes = (long)Length * ElementSize;
            int size = NativeArray<U>.ElementSize;
            if (bytes % size != 0)
                throw new InvalidOperationException($"Types {typeof(T)} ({ElementSize} bytes) and {typeof(U)} ({size} bytes) cannot be aliased: {Length} elements of {typeof(T)} are not a whole number of {typeof(U)}.");
            return new NativeArray<U>(items, (int)(bytes / size), safety, access, job);
        }

        NativeArray(Allocation items, int length, ContainerSafety safety, JobAccess access, string job)
        {
            this.items = items;
            this.length = length;
            this.safety = safety;
            this.access = access;
            this.job = job;
            minIndex = 0;
            maxIndex = length - 1;
        }

        internal unsafe void* Address => (void*)items.Address;

        // NativeArray_1.Copy.html: (src, srcIndex, dst, dstIndex, length) into a managed array.
        public static void Copy(NativeArray<T> src, int srcIndex, T[] dst, int dstIndex, int length)
        {
            for (int i = 0; i < length; i++)
                dst[dstIndex + i] = src[srcIndex + i];
        }

        // NativeArray_1.Copy.html: (src, srcIndex, dst, dstIndex, length) from a managed array.
        public static void Copy(T[] src, int srcIndex, NativeArray<T> dst, int dstIndex, int length)
        {
            for (int i = 0; i < length; i++)
                dst[dstIndex + i] = src[srcIndex + i];
        }

        public T this[int index]
        {
            get
            {
                Check(index, write: false);
                return MemoryMarshal.Cast<byte, T>(items.Bytes)[index];
            }
            set
            {
                Check(index, write: true);
                MemoryMarshal.Cast<byte, T>(items.Bytes)[index] = value;
            }
        }

        // As in 2022.3 and 6000.0: a never-allocated array disposes silently; a second Dispose, through
        // this copy or another, throws.
        public void Dispose()
        {
            if (safety == null)
                return;
            if (items == null)
                throw new ObjectDisposedException($"The {safety.Name} has been deallocated, it is not allowed to access it");
            if (safety.Disposed)
                throw new ObjectDisposedException($"The {safety.Name} has been deallocated, it is not allowed to access it");
            if (access != JobAccess.MainThread)
                throw new InvalidOperationException($"The {safety.Name} cannot be disposed inside the job {job}.");
            safety.Dispose();
            items.Free();
            items = null;
        }

        ContainerSafety IJobContainer.Safety => safety;

        object IJobContainer.ForJob(string jobName, JobAccess jobAccess, int min, int max)
        {
            NativeArray<T> copy = this;
            copy.job = jobName;
            copy.access = jobAccess;
            copy.minIndex = min;
            copy.maxIndex = max;
            return copy;
        }

        void Check(int index, bool write)
        {
            if (items == null && safety == null)
                throw new InvalidOperationException($"The {typeof(NativeArray<T>)} has not been allocated.");
            if (index < minIndex || index > maxIndex)
            {
                if (index >= 0 && index < Length)
                    throw new IndexOutOfRangeException(
                        $"Index {index} is out of restricted IJobParallelFor range [{minIndex}...{maxIndex}] in the job {job}: " +
                        "a parallel-for job may read and write only the indices it is executing, except through [ReadOnly] fields.");
                throw new IndexOutOfRangeException($"Index {index} is out of range of '{Length}' Length.");
            }
            if (safety.Disposed)
                throw new ObjectDisposedException($"The {safety.Name} has been deallocated, it is not allowed to access it");
            switch (access)
            {
                case JobAccess.MainThread:
                    safety.CheckMainThreadAccess(write);
                    break;
                case JobAccess.ReadOnly when write:
                    throw new InvalidOperationException($"The {safety.Name} has been declared as [ReadOnly] in the job {job}, but you are writing to it.");
                case JobAccess.WriteOnly when !write:
                    throw new InvalidOperationException($"The {safety.Name} has been declared as [WriteOnly] in the job {job}, but you are reading from it.");
            }
        }
    }

    /// <summary>Zeroed bytes pinned from allocation to Dispose, shared by an array and its Reinterpret views.</summary>
    sealed class Allocation
    {
        readonly byte[] bytes;
        GCHandle pin;

        public Allocation(long size)
        {
            bytes = new byte[size];
            pin = GCHandle.Alloc(bytes, GCHandleType.Pinned);
        }

        public Span<byte> Bytes => bytes;
        public IntPtr Address => pin.AddrOfPinnedObject();

        public void Free() => pin.Free();
    }
}
