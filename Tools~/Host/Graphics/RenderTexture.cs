using System;
using Rill.Sph.Host.Vulkan;
using Silk.NET.Vulkan;

namespace Rill.Sph.Host.Graphics
{
    /// <summary>
    /// A 2D image to draw into and sample from, like Unity's RenderTexture. Kept in the GENERAL layout
    /// for its whole life: every use is legal there, and the host never needs the speed of the others.
    /// </summary>
    public sealed unsafe class RenderTexture : IDisposable
    {
        readonly GraphicsContext context;
        internal readonly Image Image;
        internal readonly ImageView View;
        readonly DeviceMemory memory;

        public int Width { get; }
        public int Height { get; }
        public Format Format { get; }
        public bool IsDepth => Format == Format.D32Sfloat;

        internal RenderTexture(GraphicsContext context, int width, int height, Format format)
        {
            if (width < 1 || height < 1 || width > 8192 || height > 8192)
                throw new ArgumentOutOfRangeException(nameof(width), $"render texture {width} x {height}: each side must be in 1..8192");
            this.context = context;
            Width = width;
            Height = height;
            Format = format;
            Vk vk = context.Vk;
            Device device = context.Device.Device;

            var usage = (IsDepth ? ImageUsageFlags.DepthStencilAttachmentBit : ImageUsageFlags.ColorAttachmentBit) |
                        ImageUsageFlags.SampledBit | ImageUsageFlags.TransferSrcBit | ImageUsageFlags.TransferDstBit;
            var info = new ImageCreateInfo
            {
                SType = StructureType.ImageCreateInfo,
                ImageType = ImageType.Type2D,
                Format = format,
                Extent = new Extent3D((uint)width, (uint)height, 1),
                MipLevels = 1,
                ArrayLayers = 1,
                Samples = SampleCountFlags.Count1Bit,
                Tiling = ImageTiling.Optimal,
                Usage = usage,
                SharingMode = SharingMode.Exclusive,
                InitialLayout = ImageLayout.Undefined,
            };
            VulkanComputeDevice.Check(vk.CreateImage(device, &info, null, out Image), "vkCreateImage");
            vk.GetImageMemoryRequirements(device, Image, out MemoryRequirements needs);
            var (type, _) = context.Device.ChooseMemory(needs.MemoryTypeBits, hostVisible: false);
            var alloc = new MemoryAllocateInfo { SType = StructureType.MemoryAllocateInfo, AllocationSize = needs.Size, MemoryTypeIndex = type };
            VulkanComputeDevice.Check(vk.AllocateMemory(device, &alloc, null, out memory), "vkAllocateMemory");
            VulkanComputeDevice.Check(vk.BindImageMemory(device, Image, memory, 0), "vkBindImageMemory");

            var viewInfo = new ImageViewCreateInfo
            {
                SType = StructureType.ImageViewCreateInfo,
                Image = Image,
                ViewType = ImageViewType.Type2D,
                Format = format,
                SubresourceRange = Range,
            };
            VulkanComputeDevice.Check(vk.CreateImageView(device, &viewInfo, null, out View), "vkCreateImageView");
            context.ToGeneralLayout(this);
        }

        internal ImageSubresourceRange Range => new ImageSubresourceRange(IsDepth ? ImageAspectFlags.DepthBit : ImageAspectFlags.ColorBit, 0, 1, 0, 1);

        public void Dispose()
        {
            context.Forget(this);
            context.Vk.DestroyImageView(context.Device.Device, View, null);
            context.Vk.DestroyImage(context.Device.Device, Image, null);
            context.Vk.FreeMemory(context.Device.Device, memory, null);
        }
    }
}
