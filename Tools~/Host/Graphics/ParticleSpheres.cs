using System;
using System.Numerics;
using Rill.Sph.Core;
using Rill.Sph.Host.Vulkan;

namespace Rill.Sph.Host.Graphics
{
    /// <summary>
    /// The host's counterpart of FluidRenderer's sphere mode: Runtime/Shaders/FluidParticle.shader's
    /// colour pass, one icosphere per particle in one indexed indirect draw whose instance count is the
    /// particle count, reading positions and velocities straight from the solver's buffers. The
    /// defaults are FluidRenderer's.
    /// </summary>
    public sealed class ParticleSpheres : IDisposable
    {
        public float Radius = 0.5f;                      // share of the particle spacing
        public Vector3 SlowColor = new Vector3(0.05f, 0.25f, 0.8f), FastColor = new Vector3(0.85f, 0.95f, 1f);
        public float MaxSpeed = 2f;
        public Vector3 LightDirection = Vector3.UnitY;   // towards the light

        readonly HostShader shader;
        readonly HostMaterial material;
        readonly HostMesh mesh;
        readonly IComputeBuffer arguments;
        readonly int pass;
        int argumentsFor = -1;

        public ParticleSpheres(GraphicsContext context, int subdivisions = 1)
        {
            shader = new HostShader(context, "FluidParticle");
            material = new HostMaterial(shader);
            mesh = HostMesh.Sphere(context.Device, subdivisions);
            arguments = context.Device.CreateBuffer(ComputeBufferKind.Structured, 5, 4);
            // The colour pass is the one without a LightMode tag, the pass Built-in and URP both draw.
            pass = shader.Passes.FindIndex(p => p.Source.LightMode == "");
        }

        /// <summary>Draws into the current render target, as FluidRenderer.LateUpdate does each frame.</summary>
        public void Draw(GraphicsContext context, IComputeBuffer positions, IComputeBuffer velocities, int count, float spacing, Matrix4x4 boxToWorld)
        {
            if (count < 1 || count > positions.Count)
                throw new ArgumentOutOfRangeException(nameof(count), count, $"particle count must be in 1..{positions.Count}");
            if (argumentsFor != count)
            {
                arguments.SetData(new uint[] { (uint)mesh.IndexCount, (uint)count, 0, 0, 0 });
                argumentsFor = count;
            }
            material.SetBuffer("_Positions", positions);
            material.SetBuffer("_Velocities", velocities);
            material.SetMatrix("_BoxToWorld", boxToWorld);
            material.SetFloat("_ParticleRadius", Radius * spacing);
            material.SetVector("_SlowColor", Colour.Linear(SlowColor));
            material.SetVector("_FastColor", Colour.Linear(FastColor));
            material.SetFloat("_MaxSpeed", MaxSpeed);
            material.SetVector("_LightDirection", new Vector4(LightDirection, 0));
            context.DrawMeshIndirect(mesh, material, pass, arguments);
        }

        public void Dispose()
        {
            arguments.Dispose();
            mesh.Dispose();
            shader.Dispose();
        }
    }

    /// <summary>Colours as Unity hands them to shaders in a project in Linear colour space.</summary>
    public static class Colour
    {
        /// <summary>An sRGB colour (as Color fields are authored) in linear values, alpha 1 (IEC 61966-2-1).</summary>
        public static Vector4 Linear(Vector3 srgb) => new Vector4(ToLinear(srgb.X), ToLinear(srgb.Y), ToLinear(srgb.Z), 1);

        static float ToLinear(float c) => c <= 0.04045f ? c / 12.92f : MathF.Pow((c + 0.055f) / 1.055f, 2.4f);
    }
}
