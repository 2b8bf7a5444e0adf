using System;
using System.Numerics;
using Rill.Sph.Core;
using Silk.NET.Vulkan;

namespace Rill.Sph.Host.Graphics
{
    /// <summary>
    /// The host's counterpart of FluidRenderer's Surface mode: Runtime/Shaders/Rendering/FluidSurface.shader's
    /// passes in the order the Unity command buffer records them (impostor depth, thickness, the
    /// narrow-range filter along rows then columns, shading over the scene behind). The defaults are FluidRenderer's.
    /// </summary>
    public sealed class ScreenSpaceSurface : IDisposable
    {
        public const float NoFluid = 1e4f;

        public float Radius = 0.7f;                       // impostor radius, share of the particle spacing
        public float FilterRadius = 2.5f;                 // Gaussian sigma, in particle radii
        public float FilterRange = 3f;                    // narrow range half-width, in particle radii
        public Vector3 Absorption = new Vector3(9f, 2.5f, 1.2f);   // 1/m: red goes first, as in water
        public Vector3 SkyColor = new Vector3(0.55f, 0.7f, 0.9f), HorizonColor = new Vector3(0.9f, 0.93f, 0.95f);
        public float RefractionStrength = 300;            // pixels per m of thickness at unit slope
        public Vector3 LightDirection = Vector3.UnitY;

        readonly GraphicsContext context;
        readonly HostShader shader;
        readonly HostMaterial material;
        readonly int depthPass, thicknessPass, smoothPass, shadePass;
        RenderTexture eyeDepth, depthBuffer, thickness, smoothed, smoothedTwice;

        public ScreenSpaceSurface(GraphicsContext context)
        {
            this.context = context;
            shader = new HostShader(context, "Rendering/FluidSurface");
            material = new HostMaterial(shader);
            depthPass = shader.FindPass("Depth");
            thicknessPass = shader.FindPass("Thickness");
            smoothPass = shader.FindPass("Smooth");
            shadePass = shader.FindPass("Shade");
        }

        /// <summary>The impostors' eye depth of the last Draw, before smoothing (m; NoFluid where there is none).</summary>
        public RenderTexture RawDepth => eyeDepth;
        /// <summary>The smoothed eye depth of the last Draw (m; NoFluid where there is none).</summary>
        public RenderTexture SmoothedDepth => smoothedTwice;
        public RenderTexture Thickness => thickness;

        /// <summary>Draws the liquid over `background`, hidden where `sceneDepth` (device depth, R32F) is nearer, into
        /// `target` (all of the target's size).</summary>
        public void Draw(IComputeBuffer positions, int count, float spacing, Matrix4x4 boxToWorld, RenderTexture background, RenderTexture sceneDepth, RenderTexture target)
        {
            if (count < 1 || count > positions.Count)
                throw new ArgumentOutOfRangeException(nameof(count), count, $"particle count must be in 1..{positions.Count}");
            Allocate(target.Width, target.Height);
            float radius = Radius * spacing;
            material.SetBuffer("_Positions", positions);
            material.SetMatrix("_BoxToWorld", boxToWorld);
            material.SetFloat("_ParticleRadius", radius);
            material.SetFloat("_ThicknessScale", spacing * spacing * spacing / (4f / 3f * MathF.PI * radius * radius * radius));
            material.SetFloat("_FilterRadius", FilterRadius * radius);
            material.SetFloat("_FilterRange", FilterRange * radius);
            material.SetVector("_Absorption", new Vector4(Absorption, 0));
            material.SetVector("_SkyColor", Colour.Linear(SkyColor));
            material.SetVector("_HorizonColor", Colour.Linear(HorizonColor));
            material.SetFloat("_RefractionStrength", RefractionStrength);
            material.SetVector("_LightDirection", new Vector4(Vector3.Normalize(LightDirection), 0));
            // Every pass's uniform block holds every loose uniform, the filter's direction included.
            material.SetVector("_FilterDirection", new Vector4(1, 0, 0, 0));
            material.SetTexture("_CameraDepthTexture", sceneDepth);

            context.SetRenderTarget(new[] { eyeDepth }, depthBuffer);
            context.ClearRenderTarget(new Vector4(NoFluid));
            context.DrawProcedural(material, depthPass, 6 * count);

            context.SetRenderTarget(new[] { thickness }, null);
            context.ClearRenderTarget(Vector4.Zero);
            context.DrawProcedural(material, thicknessPass, 6 * count);

            Smooth(eyeDepth, smoothed, new Vector4(1, 0, 0, 0));
            Smooth(smoothed, smoothedTwice, new Vector4(0, 1, 0, 0));

            material.SetTexture("_FluidDepth", smoothedTwice);
            material.SetTexture("_FluidThickness", thickness);
            material.SetTexture("_FluidBackground", background);
            context.SetRenderTarget(new[] { target }, null);
            context.DrawProcedural(material, shadePass, 3);
        }

        void Smooth(RenderTexture from, RenderTexture to, Vector4 direction)
        {
            material.SetTexture("_FluidDepth", from);
            material.SetVector("_FilterDirection", direction);
            context.SetRenderTarget(new[] { to }, null);
            context.DrawProcedural(material, smoothPass, 3);
        }

        void Allocate(int width, int height)
        {
            if (eyeDepth != null && eyeDepth.Width == width && eyeDepth.Height == height) return;
            Release();
            eyeDepth = context.CreateTexture(width, height, Format.R32Sfloat);
            depthBuffer = context.CreateTexture(width, height, Format.D32Sfloat);
            thickness = context.CreateTexture(width, height, Format.R32Sfloat);
            smoothed = context.CreateTexture(width, height, Format.R32Sfloat);
            smoothedTwice = context.CreateTexture(width, height, Format.R32Sfloat);
        }

        void Release()
        {
            foreach (RenderTexture t in new[] { eyeDepth, depthBuffer, thickness, smoothed, smoothedTwice }) t?.Dispose();
        }

        public void Dispose()
        {
            Release();
            shader.Dispose();
        }
    }
}
