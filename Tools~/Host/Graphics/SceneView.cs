using System;
using System.Numerics;
using Rill.Sph.Core;
using Silk.NET.Vulkan;

namespace Rill.Sph.Host.Graphics
{
    public enum RenderMode
    {
        /// <summary>One lit sphere per particle (FluidParticle.shader), FluidRenderer's default.</summary>
        Spheres,
        /// <summary>The screen-space liquid surface (Rendering/FluidSurface.shader).</summary>
        Surface,
    }

    /// <summary>
    /// A picture of the particles in their box as a Unity camera would draw it: the host backdrop (a
    /// chequered floor and back wall), then the liquid in either render mode, into an sRGB image.
    /// </summary>
    public sealed class SceneView : IDisposable
    {
        readonly GraphicsContext context;
        readonly HostShader backdropShader;
        readonly HostMaterial backdrop;
        readonly RenderTexture background, sceneDepth, colour, depth;
        public readonly HostCamera Camera;
        public readonly Box Container;
        public ParticleSpheres Spheres { get; }
        public ScreenSpaceSurface Surface { get; }
        public int Width => colour.Width;
        public int Height => colour.Height;

        public SceneView(GraphicsContext context, HostCamera camera, Box container, int width, int height, int subdivisions)
        {
            this.context = context;
            Camera = camera;
            Container = container;
            backdropShader = new HostShader(context, System.IO.Path.Combine(HostShader.StandInDirectory(context.Device.Compiler.ShaderDirectory), "..", "Shaders", "Backdrop.shader"));
            backdrop = new HostMaterial(backdropShader);
            background = context.CreateTexture(width, height, Format.R8G8B8A8Srgb);
            // The backdrop is the far plane: nothing of the scene stands in front of the liquid.
            sceneDepth = context.CreateTexture(width, height, Format.R32Sfloat);
            colour = context.CreateTexture(width, height, Format.R8G8B8A8Srgb);
            depth = context.CreateTexture(width, height, Format.D32Sfloat);
            Spheres = new ParticleSpheres(context, subdivisions);
            Surface = new ScreenSpaceSurface(context);
        }

        public void SetLight(Vector3 towardsLight)
        {
            Spheres.LightDirection = Vector3.Normalize(towardsLight);
            Surface.LightDirection = Vector3.Normalize(towardsLight);
        }

        /// <summary>Records the picture (call GraphicsContext.Submit, or Read, to run it).</summary>
        public void Record(RenderMode mode, IComputeBuffer positions, IComputeBuffer velocities, int count, float spacing)
        {
            context.SetCamera(Camera, Width, Height);
            Matrix4x4.Invert(Camera.WorldToClip(Width, Height), out Matrix4x4 clipToWorld);
            backdrop.SetMatrix("_ClipToWorld", clipToWorld);
            backdrop.SetVector("_CameraPosition", new Vector4(Camera.Position, 1));
            backdrop.SetVector("_BoxMin", new Vector4(Container.Min, 0));
            backdrop.SetVector("_BoxMax", new Vector4(Container.Max, 0));
            backdrop.SetFloat("_TileSize", 0.1f);
            RenderTexture behind = mode == RenderMode.Surface ? background : colour;
            context.SetRenderTarget(new[] { behind }, null);
            context.DrawProcedural(backdrop, 0, 3);

            if (mode == RenderMode.Spheres)
            {
                context.SetRenderTarget(new[] { colour }, depth);
                context.ClearRenderTarget(null, depth: true);
                Spheres.Draw(context, positions, velocities, count, spacing, Matrix4x4.Identity);
            }
            else
            {
                context.SetRenderTarget(new[] { sceneDepth }, null);
                context.ClearRenderTarget(Vector4.One);
                Surface.Draw(positions, count, spacing, Matrix4x4.Identity, background, sceneDepth, colour);
            }
        }

        /// <summary>The picture as RGBA bytes, row 0 at the top.</summary>
        public byte[] Read() => context.ReadBytes(colour);

        public void Dispose()
        {
            Surface.Dispose();
            Spheres.Dispose();
            backdropShader.Dispose();
            foreach (RenderTexture t in new[] { background, sceneDepth, colour, depth }) t.Dispose();
        }
    }
}
