using System;
using System.Collections.Generic;
using System.Numerics;
using System.Runtime.InteropServices;
using Rill.Sph.Core;
using Rill.Sph.Host.Vulkan;

namespace Rill.Sph.Host.Graphics
{
    /// <summary>
    /// Values for a drawing program's uniforms, buffers and textures by the names the HLSL declares,
    /// like a Unity Material with a MaterialPropertyBlock. Matrices are given as they act on column
    /// vectors, mul(M, v), and stored column by column: HLSL's default column_major packing, which is
    /// also the memory order of Unity's Matrix4x4.
    /// </summary>
    public sealed class HostMaterial
    {
        internal readonly Dictionary<string, byte[]> Values = new Dictionary<string, byte[]>();
        internal readonly Dictionary<string, VulkanBuffer> Buffers = new Dictionary<string, VulkanBuffer>();
        internal readonly Dictionary<string, RenderTexture> Textures = new Dictionary<string, RenderTexture>();

        public HostShader Shader { get; }

        public HostMaterial(HostShader shader) => Shader = shader;

        public void SetFloat(string name, float value) => Values[name] = Bytes(value);
        public void SetVector(string name, Vector4 value) => Values[name] = Bytes(value);
        public void SetMatrix(string name, Matrix4x4 value) => Values[name] = ColumnMajor(value);
        public void SetBuffer(string name, IComputeBuffer buffer) => Buffers[name] = (VulkanBuffer)buffer;
        public void SetTexture(string name, RenderTexture texture) => Textures[name] = texture;

        internal static byte[] ColumnMajor(Matrix4x4 m) => Bytes(Matrix4x4.Transpose(m));

        internal static byte[] Bytes<T>(T value) where T : unmanaged
        {
            var bytes = new byte[Marshal.SizeOf<T>()];
            MemoryMarshal.Write(bytes, in value);
            return bytes;
        }
    }
}
