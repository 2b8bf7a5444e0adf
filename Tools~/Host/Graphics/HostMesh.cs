using System;
using System.Linq;
using System.Numerics;
using Rill.Sph.Core;
using Rill.Sph.Host.Vulkan;

namespace Rill.Sph.Host.Graphics
{
    /// <summary>A triangle mesh with positions and normals in buffers the graphics path binds by semantic.</summary>
    public sealed class HostMesh : IDisposable
    {
        internal readonly VulkanBuffer Positions, Normals, Indices;
        public int IndexCount { get; }

        public HostMesh(VulkanComputeDevice device, Vector3[] positions, Vector3[] normals, int[] triangles)
        {
            IndexCount = triangles.Length;
            Positions = Upload(device, positions.SelectMany(p => new[] { p.X, p.Y, p.Z }).ToArray());
            Normals = Upload(device, normals.SelectMany(p => new[] { p.X, p.Y, p.Z }).ToArray());
            Indices = (VulkanBuffer)device.CreateBuffer(ComputeBufferKind.Structured, triangles.Length, 4);
            Indices.SetData(triangles);
        }

        /// <summary>The renderer's sphere: Runtime/Rendering/Icosphere, the mesh Unity draws.</summary>
        public static HostMesh Sphere(VulkanComputeDevice device, int subdivisions)
        {
            var (vertices, triangles) = Icosphere.Create(subdivisions);
            return new HostMesh(device, vertices, vertices, triangles);
        }

        static VulkanBuffer Upload(VulkanComputeDevice device, float[] data)
        {
            var buffer = (VulkanBuffer)device.CreateBuffer(ComputeBufferKind.Structured, data.Length / 3, 12);
            buffer.SetData(data);
            return buffer;
        }

        public void Dispose()
        {
            Positions.Dispose();
            Normals.Dispose();
            Indices.Dispose();
        }
    }
}
