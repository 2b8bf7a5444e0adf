using System;
using System.Runtime.CompilerServices;
using Rill.Sph.Core;
using Silk.NET.Vulkan;
using VkBuffer = Silk.NET.Vulkan.Buffer;

namespace Rill.Sph.Host.Vulkan
{
    /// <summary>
    /// A Vulkan buffer in device-local memory where there is such, mapped directly where that memory is
    /// also host-visible (lavapipe, integrated GPUs), copied through a staging buffer otherwise.
    /// </summary>
    public sealed unsafe class VulkanBuffer : IComputeBuffer
    {
        readonly VulkanComputeDevice device;
        internal readonly VkBuffer Handle;
        readonly DeviceMemory memory;
        readonly byte* mapped;
        bool disposed;

        public int Count { get; }
        public int Stride { get; }
        public ComputeBufferKind Kind { get; }
        public ulong Size => (ulong)Count * (ulong)Stride;

        internal VulkanBuffer(VulkanComputeDevice device, ComputeBufferKind kind, int count, int stride, bool hostVisible)
        {
            this.device = device;
            Kind = kind;
            Count = count;
            Stride = stride;
            Vk vk = device.Vk;

            var info = new BufferCreateInfo
            {
                SType = StructureType.BufferCreateInfo,
                Size = Size,
                Usage = BufferUsageFlags.StorageBufferBit | BufferUsageFlags.UniformBufferBit |
                        BufferUsageFlags.TransferSrcBit | BufferUsageFlags.TransferDstBit |
                        // The graphics path draws from the same buffers: meshes, and the arguments of indirect draws.
                        BufferUsageFlags.VertexBufferBit | BufferUsageFlags.IndexBufferBit | BufferUsageFlags.IndirectBufferBit,
                SharingMode = SharingMode.Exclusive,
            };
            VulkanComputeDevice.Check(vk.CreateBuffer(device.Device, &info, null, out Handle), "vkCreateBuffer");
            vk.GetBufferMemoryRequirements(device.Device, Handle, out MemoryRequirements needs);

            var (type, mappable) = device.ChooseMemory(needs.MemoryTypeBits, hostVisible);
            var alloc = new MemoryAllocateInfo { SType = StructureType.MemoryAllocateInfo, AllocationSize = needs.Size, MemoryTypeIndex = type };
            VulkanComputeDevice.Check(vk.AllocateMemory(device.Device, &alloc, null, out memory), "vkAllocateMemory");
            VulkanComputeDevice.Check(vk.BindBufferMemory(device.Device, Handle, memory, 0), "vkBindBufferMemory");

            if (mappable)
            {
                void* p;
                VulkanComputeDevice.Check(vk.MapMemory(device.Device, memory, 0, Vk.WholeSize, 0, &p), "vkMapMemory");
                mapped = (byte*)p;
                Unsafe.InitBlockUnaligned(mapped, 0, (uint)Size);
            }
            else
            {
                // New GPU memory may hold anything, NaN included.
                CommandBuffer cb = device.BeginRecording();
                vk.CmdFillBuffer(cb, Handle, 0, Vk.WholeSize, 0);
                device.Barrier(cb);
            }
        }

        /// <summary>Writes bytes straight into a host-visible buffer (the loose-constant ring).</summary>
        internal byte* Mapped => mapped;

        public void SetData<T>(T[] data) where T : unmanaged
        {
            ulong bytes = CheckLength<T>(data.Length);
            device.Flush();
            fixed (T* source = data)
            {
                if (mapped != null)
                    System.Buffer.MemoryCopy(source, mapped, Size, bytes);
                else
                    using (var staging = new VulkanBuffer(device, Kind, (int)((bytes + 3) / 4), 4, hostVisible: true))
                    {
                        System.Buffer.MemoryCopy(source, staging.mapped, bytes, bytes);
                        Copy(staging, this, bytes);
                    }
            }
        }

        public void GetData<T>(T[] data) where T : unmanaged => GetData(data, 0);

        public void GetData<T>(T[] data, int first) where T : unmanaged
        {
            if (first < 0) throw new ArgumentOutOfRangeException(nameof(first), first, "must be >= 0");
            ulong offset = (ulong)first * (ulong)sizeof(T);
            ulong bytes = CheckLength<T>(data.Length, offset);
            device.Flush();
            device.Readbacks++;
            fixed (T* target = data)
            {
                if (mapped != null)
                    System.Buffer.MemoryCopy(mapped + offset, target, bytes, bytes);
                else
                    using (var staging = new VulkanBuffer(device, Kind, (int)((bytes + 3) / 4), 4, hostVisible: true))
                    {
                        Copy(this, staging, bytes, offset);
                        System.Buffer.MemoryCopy(staging.mapped, target, bytes, bytes);
                    }
            }
        }

        void Copy(VulkanBuffer from, VulkanBuffer to, ulong bytes, ulong fromOffset = 0)
        {
            CommandBuffer cb = device.BeginRecording();
            var region = new BufferCopy(fromOffset, 0, bytes);
            device.Vk.CmdCopyBuffer(cb, from.Handle, to.Handle, 1, &region);
            device.Barrier(cb);
            device.Flush();
        }

        ulong CheckLength<T>(int length, ulong offset = 0) where T : unmanaged
        {
            if (disposed) throw new ObjectDisposedException(nameof(VulkanBuffer));
            ulong bytes = (ulong)length * (ulong)sizeof(T);
            if (offset + bytes > Size)
                throw new ArgumentException($"{length} elements of {sizeof(T)} bytes from byte {offset} do not fit a buffer of {Count} x {Stride} bytes");
            return bytes;
        }

        public void Dispose()
        {
            if (disposed) return;
            disposed = true;
            device.Flush();
            if (mapped != null) device.Vk.UnmapMemory(device.Device, memory);
            device.Vk.DestroyBuffer(device.Device, Handle, null);
            device.Vk.FreeMemory(device.Device, memory, null);
            device.Forget(this);
        }
    }
}
