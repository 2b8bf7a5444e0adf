using System;
using System.Collections.Generic;
using System.Linq;
using System.Runtime.InteropServices;
using Rill.Sph.Core;
using Silk.NET.Core.Native;
using Silk.NET.Vulkan;
using VkBuffer = Silk.NET.Vulkan.Buffer;

namespace Rill.Sph.Host.Vulkan
{
    /// <summary>
    /// IComputeDevice on Vulkan: the kernels of Runtime/Shaders compiled to SPIR-V, resources bound
    /// by the names reflection reports. Dispatches are recorded into one command buffer and
    /// submitted when data is read or written (or Flush is called), each timed with timestamp queries.
    /// </summary>
    public sealed unsafe class VulkanComputeDevice : IComputeDevice
    {
        const int MaxDispatchesPerBatch = 2048;
        const int LooseConstantBytesPerDispatch = 256;

        internal readonly Vk Vk;
        internal readonly Device Device;
        readonly Instance instance;
        readonly PhysicalDevice physicalDevice;
        readonly Queue queue;
        readonly uint queueFamily;
        readonly CommandPool commandPool;
        readonly CommandBuffer commandBuffer;
        readonly Fence fence;
        readonly DescriptorPool descriptorPool;
        readonly QueryPool queryPool;
        readonly PhysicalDeviceMemoryProperties memoryProperties;
        readonly double timestampPeriodNs;
        readonly bool timestampsValid;
        readonly ulong uniformAlignment;
        /// <summary>The kernels of every .compute file loaded so far, by file name: made once, shared by its shaders.</summary>
        internal readonly Dictionary<string, object> CompiledShaders = new Dictionary<string, object>();
        readonly List<string> batchKernels = new List<string>();
        readonly Dictionary<string, KernelTiming> timings = new Dictionary<string, KernelTiming>();
        readonly HashSet<VulkanBuffer> liveBuffers = new HashSet<VulkanBuffer>();
        internal readonly VulkanBuffer LooseConstants;
        /// <summary>The queue the graphics path (Tools~/Host/Graphics) submits to after the kernels' work.</summary>
        internal Queue Queue => queue;
        internal uint QueueFamily => queueFamily;
        /// <summary>Whether the chosen queue family also draws (true of lavapipe and of GPUs' first family).</summary>
        internal bool QueueDraws { get; }
        public readonly ShaderCompiler Compiler;
        /// <summary>The validation layer's report, when it is on; null otherwise.</summary>
        public readonly VulkanValidation Validation;
        bool recording;
        int looseConstantOffset;
        bool disposed;

        public string Name { get; }
        public PhysicalDeviceType DeviceType { get; }

        /// <summary>Opens the preferred Vulkan device: $RILL_DEVICE (part of its name) if set, else a
        /// discrete GPU, an integrated one, a virtual one, then a CPU implementation such as lavapipe.
        /// With validation (or RILL_VALIDATION set), under the Khronos validation layer.</summary>
        public VulkanComputeDevice(ShaderCompiler compiler = null, VulkanValidation validation = null)
        {
            Compiler = compiler ?? new ShaderCompiler(ShaderCompiler.FindShaderDirectory(), ShaderCompiler.DefaultCacheDirectory());
            Validation = validation ?? VulkanValidation.FromEnvironment();
            try
            {
                Vk = Vk.GetApi();
            }
            catch (Exception e)
            {
                throw new InvalidOperationException("the Vulkan loader (libvulkan1) is not installed: " + e.Message, e);
            }

            IntPtr appName = SilkMarshal.StringToPtr("rill");
            try
            {
                var app = new ApplicationInfo
                {
                    SType = StructureType.ApplicationInfo,
                    PApplicationName = (byte*)appName,
                    PEngineName = (byte*)appName,
                    ApiVersion = Vk.Version11,
                };
                var createInfo = new InstanceCreateInfo { SType = StructureType.InstanceCreateInfo, PApplicationInfo = &app };
                Validation?.Prepare(Vk, &createInfo);
                Check(Vk.CreateInstance(&createInfo, null, out instance), "vkCreateInstance");
                Validation?.Attach(Vk, instance);
            }
            finally
            {
                SilkMarshal.Free(appName);
            }

            physicalDevice = ChoosePhysicalDevice(out PhysicalDeviceProperties properties, out queueFamily, out timestampsValid);
            Name = SilkMarshal.PtrToString((IntPtr)properties.DeviceName);
            DeviceType = properties.DeviceType;
            timestampPeriodNs = properties.Limits.TimestampPeriod;
            uniformAlignment = Math.Max(properties.Limits.MinUniformBufferOffsetAlignment, 16);
            Vk.GetPhysicalDeviceMemoryProperties(physicalDevice, out memoryProperties);
            QueueDraws = FamilyDraws(physicalDevice, queueFamily);

            float priority = 1f;
            var queueInfo = new DeviceQueueCreateInfo
            {
                SType = StructureType.DeviceQueueCreateInfo,
                QueueFamilyIndex = queueFamily,
                QueueCount = 1,
                PQueuePriorities = &priority,
            };
            var deviceInfo = new DeviceCreateInfo { SType = StructureType.DeviceCreateInfo, QueueCreateInfoCount = 1, PQueueCreateInfos = &queueInfo };
            Check(Vk.CreateDevice(physicalDevice, &deviceInfo, null, out Device), "vkCreateDevice");
            Vk.GetDeviceQueue(Device, queueFamily, 0, out queue);

            var poolInfo = new CommandPoolCreateInfo
            {
                SType = StructureType.CommandPoolCreateInfo,
                QueueFamilyIndex = queueFamily,
                Flags = CommandPoolCreateFlags.ResetCommandBufferBit,
            };
            Check(Vk.CreateCommandPool(Device, &poolInfo, null, out commandPool), "vkCreateCommandPool");
            var allocInfo = new CommandBufferAllocateInfo
            {
                SType = StructureType.CommandBufferAllocateInfo,
                CommandPool = commandPool,
                Level = CommandBufferLevel.Primary,
                CommandBufferCount = 1,
            };
            Check(Vk.AllocateCommandBuffers(Device, &allocInfo, out commandBuffer), "vkAllocateCommandBuffers");
            var fenceInfo = new FenceCreateInfo { SType = StructureType.FenceCreateInfo };
            Check(Vk.CreateFence(Device, &fenceInfo, null, out fence), "vkCreateFence");

            var sizes = stackalloc DescriptorPoolSize[2];
            sizes[0] = new DescriptorPoolSize(DescriptorType.StorageBuffer, MaxDispatchesPerBatch * 12);
            sizes[1] = new DescriptorPoolSize(DescriptorType.UniformBuffer, MaxDispatchesPerBatch * 2);
            var descriptorPoolInfo = new DescriptorPoolCreateInfo
            {
                SType = StructureType.DescriptorPoolCreateInfo,
                MaxSets = MaxDispatchesPerBatch,
                PoolSizeCount = 2,
                PPoolSizes = sizes,
            };
            Check(Vk.CreateDescriptorPool(Device, &descriptorPoolInfo, null, out descriptorPool), "vkCreateDescriptorPool");

            var queryInfo = new QueryPoolCreateInfo
            {
                SType = StructureType.QueryPoolCreateInfo,
                QueryType = QueryType.Timestamp,
                QueryCount = 2 * MaxDispatchesPerBatch,
            };
            Check(Vk.CreateQueryPool(Device, &queryInfo, null, out queryPool), "vkCreateQueryPool");

            LooseConstants = new VulkanBuffer(this, ComputeBufferKind.Constant, MaxDispatchesPerBatch * LooseConstantBytesPerDispatch, 1, hostVisible: true);
        }

        public IComputeShader LoadShader(string name)
        {
            ThrowIfDisposed();
            return new VulkanComputeShader(this, name);
        }

        public IComputeBuffer CreateBuffer(ComputeBufferKind kind, int count, int stride)
        {
            ThrowIfDisposed();
            if (count <= 0) throw new ArgumentOutOfRangeException(nameof(count), count, "buffer count must be > 0");
            if (stride <= 0 || stride % 4 != 0) throw new ArgumentOutOfRangeException(nameof(stride), stride, "buffer stride must be a positive multiple of 4");
            var buffer = new VulkanBuffer(this, kind, count, stride, hostVisible: false);
            liveBuffers.Add(buffer);
            return buffer;
        }

        /// <summary>GPU time per kernel since the last ResetTimings, from timestamp queries.</summary>
        public IReadOnlyDictionary<string, KernelTiming> Timings
        {
            get
            {
                Flush();
                return timings;
            }
        }

        public bool HasTimestamps => timestampsValid;

        public void ResetTimings() => timings.Clear();

        /// <summary>Submits everything recorded and waits for it.</summary>
        public void Flush()
        {
            if (!recording) return;
            Check(Vk.EndCommandBuffer(commandBuffer), "vkEndCommandBuffer");
            CommandBuffer cb = commandBuffer;
            var submit = new SubmitInfo { SType = StructureType.SubmitInfo, CommandBufferCount = 1, PCommandBuffers = &cb };
            Fence f = fence;
            Check(Vk.QueueSubmit(queue, 1, &submit, f), "vkQueueSubmit");
            Check(Vk.WaitForFences(Device, 1, &f, true, ulong.MaxValue), "vkWaitForFences");
            Check(Vk.ResetFences(Device, 1, &f), "vkResetFences");
            recording = false;

            if (timestampsValid && batchKernels.Count > 0)
            {
                var stamps = new ulong[2 * batchKernels.Count];
                fixed (ulong* p = stamps)
                    Check(Vk.GetQueryPoolResults(Device, queryPool, 0, (uint)stamps.Length, (nuint)(stamps.Length * 8), p, 8,
                        QueryResultFlags.Result64Bit | QueryResultFlags.ResultWaitBit), "vkGetQueryPoolResults");
                for (int i = 0; i < batchKernels.Count; i++)
                {
                    timings.TryGetValue(batchKernels[i], out KernelTiming t);
                    t.Dispatches++;
                    t.Milliseconds += (stamps[2 * i + 1] - stamps[2 * i]) * timestampPeriodNs * 1e-6;
                    timings[batchKernels[i]] = t;
                }
            }
            batchKernels.Clear();
            looseConstantOffset = 0;
            Check(Vk.ResetDescriptorPool(Device, descriptorPool, 0), "vkResetDescriptorPool");
        }

        internal CommandBuffer BeginRecording()
        {
            if (!recording)
            {
                var begin = new CommandBufferBeginInfo { SType = StructureType.CommandBufferBeginInfo, Flags = CommandBufferUsageFlags.OneTimeSubmitBit };
                Check(Vk.BeginCommandBuffer(commandBuffer, &begin), "vkBeginCommandBuffer");
                Vk.CmdResetQueryPool(commandBuffer, queryPool, 0, 2 * MaxDispatchesPerBatch);
                recording = true;
            }
            return commandBuffer;
        }

        /// <summary>Room for one dispatch's loose constants; flushes first when the batch is full.</summary>
        internal (DescriptorSet set, int constantOffset) BeginDispatch(DescriptorSetLayout layout)
        {
            if (batchKernels.Count == MaxDispatchesPerBatch)
                Flush();
            BeginRecording();
            var info = new DescriptorSetAllocateInfo
            {
                SType = StructureType.DescriptorSetAllocateInfo,
                DescriptorPool = descriptorPool,
                DescriptorSetCount = 1,
                PSetLayouts = &layout,
            };
            Check(Vk.AllocateDescriptorSets(Device, &info, out DescriptorSet set), "vkAllocateDescriptorSets");
            int offset = looseConstantOffset;
            looseConstantOffset += LooseConstantBytesPerDispatch;
            return (set, offset);
        }

        internal void RecordDispatch(string kernel, Pipeline pipeline, PipelineLayout layout, DescriptorSet set, uint x, uint y, uint z)
        {
            CommandBuffer cb = commandBuffer;
            uint query = (uint)(2 * batchKernels.Count);
            batchKernels.Add(kernel);
            Vk.CmdBindPipeline(cb, PipelineBindPoint.Compute, pipeline);
            Vk.CmdBindDescriptorSets(cb, PipelineBindPoint.Compute, layout, 0, 1, &set, 0, null);
            Vk.CmdWriteTimestamp(cb, PipelineStageFlags.TopOfPipeBit, queryPool, query);
            Vk.CmdDispatch(cb, x, y, z);
            Vk.CmdWriteTimestamp(cb, PipelineStageFlags.BottomOfPipeBit, queryPool, query + 1);
            Barrier(cb);
        }

        /// <summary>Every write before it is visible to every read and write after it.</summary>
        internal void Barrier(CommandBuffer cb)
        {
            var barrier = new MemoryBarrier
            {
                SType = StructureType.MemoryBarrier,
                SrcAccessMask = AccessFlags.ShaderWriteBit | AccessFlags.TransferWriteBit,
                DstAccessMask = AccessFlags.ShaderReadBit | AccessFlags.ShaderWriteBit | AccessFlags.TransferReadBit | AccessFlags.TransferWriteBit | AccessFlags.UniformReadBit,
            };
            var stages = PipelineStageFlags.ComputeShaderBit | PipelineStageFlags.TransferBit;
            Vk.CmdPipelineBarrier(cb, stages, stages, 0, 1, &barrier, 0, null, 0, null);
        }

        internal ulong AlignUniform(ulong size) => (size + uniformAlignment - 1) / uniformAlignment * uniformAlignment;
        internal int LooseConstantStride => LooseConstantBytesPerDispatch;

        /// <summary>Device-local memory the host can map if there is such, else device-local, else host memory;
        /// staging buffers (hostVisible) always get mappable memory.</summary>
        internal (uint type, bool mappable) ChooseMemory(uint typeBits, bool hostVisible)
        {
            var host = MemoryPropertyFlags.HostVisibleBit | MemoryPropertyFlags.HostCoherentBit;
            var preferences = hostVisible
                ? new[] { host }
                : new[] { MemoryPropertyFlags.DeviceLocalBit | host, MemoryPropertyFlags.DeviceLocalBit, host };
            foreach (MemoryPropertyFlags wanted in preferences)
                for (uint i = 0; i < memoryProperties.MemoryTypeCount; i++)
                {
                    MemoryPropertyFlags flags = memoryProperties.MemoryTypes[(int)i].PropertyFlags;
                    if ((typeBits & (1u << (int)i)) != 0 && (flags & wanted) == wanted)
                        return (i, (flags & host) == host);
                }
            throw new InvalidOperationException("no Vulkan memory type fits a buffer");
        }

        internal void Forget(VulkanBuffer buffer) => liveBuffers.Remove(buffer);

        /// <summary>GetData calls since the device opened: each one waits for the GPU.</summary>
        public long Readbacks { get; internal set; }

        /// <summary>Buffers created by CreateBuffer and not yet disposed.</summary>
        public int LiveBufferCount => liveBuffers.Count;

        PhysicalDevice ChoosePhysicalDevice(out PhysicalDeviceProperties chosenProperties, out uint family, out bool timestamps)
        {
            uint count = 0;
            Check(Vk.EnumeratePhysicalDevices(instance, &count, null), "vkEnumeratePhysicalDevices");
            if (count == 0)
                throw new InvalidOperationException("no Vulkan device found; install mesa-vulkan-drivers for lavapipe, or a GPU driver");
            var devices = new PhysicalDevice[count];
            fixed (PhysicalDevice* p = devices)
                Check(Vk.EnumeratePhysicalDevices(instance, &count, p), "vkEnumeratePhysicalDevices");

            string wanted = Environment.GetEnvironmentVariable("RILL_DEVICE");
            var candidates = new List<(PhysicalDevice device, PhysicalDeviceProperties props, uint family, bool timestamps, int rank)>();
            foreach (PhysicalDevice device in devices)
            {
                Vk.GetPhysicalDeviceProperties(device, out PhysicalDeviceProperties props);
                string name = SilkMarshal.PtrToString((IntPtr)props.DeviceName);
                if (!string.IsNullOrEmpty(wanted) && name.IndexOf(wanted, StringComparison.OrdinalIgnoreCase) < 0) continue;

                uint familyCount = 0;
                Vk.GetPhysicalDeviceQueueFamilyProperties(device, &familyCount, null);
                var families = new QueueFamilyProperties[familyCount];
                fixed (QueueFamilyProperties* f = families)
                    Vk.GetPhysicalDeviceQueueFamilyProperties(device, &familyCount, f);
                for (uint i = 0; i < familyCount; i++)
                {
                    if ((families[i].QueueFlags & QueueFlags.ComputeBit) == 0) continue;
                    int rank = props.DeviceType switch
                    {
                        PhysicalDeviceType.DiscreteGpu => 0,
                        PhysicalDeviceType.IntegratedGpu => 1,
                        PhysicalDeviceType.VirtualGpu => 2,
                        _ => 3,
                    };
                    candidates.Add((device, props, i, families[i].TimestampValidBits > 0 && props.Limits.TimestampComputeAndGraphics, rank));
                    break;
                }
            }
            if (candidates.Count == 0)
                throw new InvalidOperationException(string.IsNullOrEmpty(wanted)
                    ? "no Vulkan device with a compute queue found"
                    : $"no Vulkan device with a compute queue matches RILL_DEVICE='{wanted}'");
            var best = candidates.OrderBy(c => c.rank).First();
            chosenProperties = best.props;
            family = best.family;
            timestamps = best.timestamps;
            return best.device;
        }

        bool FamilyDraws(PhysicalDevice device, uint family)
        {
            uint count = 0;
            Vk.GetPhysicalDeviceQueueFamilyProperties(device, &count, null);
            var families = new QueueFamilyProperties[count];
            fixed (QueueFamilyProperties* f = families)
                Vk.GetPhysicalDeviceQueueFamilyProperties(device, &count, f);
            return (families[family].QueueFlags & QueueFlags.GraphicsBit) != 0;
        }

        internal static void Check(Result result, string call)
        {
            if (result != Result.Success)
                throw new InvalidOperationException($"{call} failed: {result}");
        }

        void ThrowIfDisposed()
        {
            if (disposed) throw new ObjectDisposedException(nameof(VulkanComputeDevice));
        }

        public void Dispose()
        {
            if (disposed) return;
            if (recording) Flush();
            disposed = true;
            Vk.DeviceWaitIdle(Device);
            foreach (object compiled in CompiledShaders.Values) VulkanComputeShader.DestroyKernels(this, compiled);
            foreach (VulkanBuffer b in liveBuffers.ToArray()) b.Dispose();
            LooseConstants.Dispose();
            Vk.DestroyQueryPool(Device, queryPool, null);
            Vk.DestroyDescriptorPool(Device, descriptorPool, null);
            Vk.DestroyFence(Device, fence, null);
            Vk.DestroyCommandPool(Device, commandPool, null);
            Vk.DestroyDevice(Device, null);
            Validation?.Detach(Vk, instance);
            Vk.DestroyInstance(instance, null);
            Validation?.Release();
            Vk.Dispose();
        }
    }

    /// <summary>Accumulated GPU time of one kernel.</summary>
    public struct KernelTiming
    {
        public int Dispatches;
        public double Milliseconds;
    }
}
