using UnityEngine;
using UnityEngine.Rendering;

namespace Rill.Sph
{
    /// <summary>
    /// Records the screen-space surface (Shaders/Rendering/FluidSurface.shader) into a command buffer, for
    /// any pipeline: impostor depth and thickness into temporary targets, the narrow-range filter along
    /// rows then columns, then the shading over a copy of what the camera drew so far, back into the
    /// camera's colour target. Takes buffers, not the simulator. The host records the same passes in
    /// the same order (Tools~/Host/Graphics/ScreenSpaceSurface.cs).
    /// </summary>
    public sealed class FluidSurfacePass
    {
        public const float NoFluid = 1e4f;

        static readonly int PositionsId = Shader.PropertyToID("_Positions");
        static readonly int BoxToWorldId = Shader.PropertyToID("_BoxToWorld");
        static readonly int RadiusId = Shader.PropertyToID("_ParticleRadius");
        static readonly int ThicknessScaleId = Shader.PropertyToID("_ThicknessScale");
        static readonly int FilterRadiusId = Shader.PropertyToID("_FilterRadius");
        static readonly int FilterRangeId = Shader.PropertyToID("_FilterRange");
        static readonly int AbsorptionId = Shader.PropertyToID("_Absorption");
        static readonly int LightDirectionId = Shader.PropertyToID("_LightDirection");
        static readonly int SkyColorId = Shader.PropertyToID("_SkyColor");
        static readonly int HorizonColorId = Shader.PropertyToID("_HorizonColor");
        static readonly int RefractionStrengthId = Shader.PropertyToID("_RefractionStrength");
        static readonly int FilterDirectionId = Shader.PropertyToID("_FilterDirection");
        static readonly int FluidDepthId = Shader.PropertyToID("_FluidDepth");
        static readonly int FluidThicknessId = Shader.PropertyToID("_FluidThickness");
        static readonly int FluidBackgroundId = Shader.PropertyToID("_FluidBackground");
        static readonly int EyeDepthId = Shader.PropertyToID("_RillEyeDepth");
        static readonly int SmoothedId = Shader.PropertyToID("_RillSmoothed");
        static readonly int SmoothedTwiceId = Shader.PropertyToID("_RillSmoothedTwice");

        readonly Material material;
        readonly MaterialPropertyBlock properties = new MaterialPropertyBlock();
        readonly int depthPass, thicknessPass, smoothPass, shadePass;

        public FluidSurfacePass(Shader shader)
        {
            material = new Material(shader);
            depthPass = material.FindPass("Depth");
            thicknessPass = material.FindPass("Thickness");
            smoothPass = material.FindPass("Smooth");
            shadePass = material.FindPass("Shade");
        }

        public struct Settings
        {
            public float Radius, FilterRadius, FilterRange, RefractionStrength;
            public Vector3 Absorption, LightDirection;
            public Color SkyColor, HorizonColor;
        }

        public void Record(CommandBuffer cmd, RenderTargetIdentifier cameraTarget, int width, int height,
            GraphicsBuffer positions, int count, float spacing, Matrix4x4 boxToWorld, Settings s)
        {
            float radius = s.Radius * spacing;
            properties.SetBuffer(PositionsId, positions);
            properties.SetMatrix(BoxToWorldId, boxToWorld);
            properties.SetFloat(RadiusId, radius);
            // The chords of overlapping spheres sum to the liquid's depth once scaled by the volume each stands for.
            properties.SetFloat(ThicknessScaleId, spacing * spacing * spacing / (4f / 3f * Mathf.PI * radius * radius * radius));
            properties.SetFloat(FilterRadiusId, s.FilterRadius * radius);
            properties.SetFloat(FilterRangeId, s.FilterRange * radius);
            properties.SetVector(AbsorptionId, s.Absorption);
            properties.SetVector(LightDirectionId, s.LightDirection.normalized);
            properties.SetColor(SkyColorId, s.SkyColor);
            properties.SetColor(HorizonColorId, s.HorizonColor);
            properties.SetFloat(RefractionStrengthId, s.RefractionStrength);

            cmd.GetTemporaryRT(EyeDepthId, width, height, 32, FilterMode.Point, RenderTextureFormat.RFloat);
            cmd.GetTemporaryRT(FluidThicknessId, width, height, 0, FilterMode.Point, RenderTextureFormat.RFloat);
            cmd.GetTemporaryRT(SmoothedId, width, height, 0, FilterMode.Point, RenderTextureFormat.RFloat);
            cmd.GetTemporaryRT(SmoothedTwiceId, width, height, 0, FilterMode.Point, RenderTextureFormat.RFloat);
            cmd.GetTemporaryRT(FluidBackgroundId, width, height, 0, FilterMode.Point, RenderTextureFormat.DefaultHDR);
            cmd.Blit(cameraTarget, FluidBackgroundId);

            cmd.SetRenderTarget(EyeDepthId);
            cmd.ClearRenderTarget(true, true, new Color(NoFluid, NoFluid, NoFluid, NoFluid));
            cmd.DrawProcedural(Matrix4x4.identity, material, depthPass, MeshTopology.Triangles, 6 * count, 1, properties);

            cmd.SetRenderTarget(FluidThicknessId);
            cmd.ClearRenderTarget(false, true, new Color(0, 0, 0, 0));
            cmd.DrawProcedural(Matrix4x4.identity, material, thicknessPass, MeshTopology.Triangles, 6 * count, 1, properties);

            Smooth(cmd, EyeDepthId, SmoothedId, new Vector4(1, 0, 0, 0));
            Smooth(cmd, SmoothedId, SmoothedTwiceId, new Vector4(0, 1, 0, 0));

            cmd.SetGlobalTexture(FluidDepthId, SmoothedTwiceId);
            cmd.SetGlobalTexture(FluidThicknessId, FluidThicknessId);
            cmd.SetGlobalTexture(FluidBackgroundId, FluidBackgroundId);
            cmd.SetRenderTarget(cameraTarget);
            cmd.DrawProcedural(Matrix4x4.identity, material, shadePass, MeshTopology.Triangles, 3, 1, properties);

            foreach (int id in new[] { EyeDepthId, FluidThicknessId, SmoothedId, SmoothedTwiceId, FluidBackgroundId })
                cmd.ReleaseTemporaryRT(id);
        }

        // The direction is a global, set in the command stream: a property block's values are copied
        // once per draw, so the two directions need two recorded values.
        void Smooth(CommandBuffer cmd, int from, int to, Vector4 direction)
        {
            cmd.SetGlobalTexture(FluidDepthId, from);
            cmd.SetGlobalVector(FilterDirectionId, direction);
            cmd.SetRenderTarget(to);
            cmd.DrawProcedural(Matrix4x4.identity, material, smoothPass, MeshTopology.Triangles, 3, 1, properties);
        }

        public void Release()
        {
            if (Application.isPlaying) Object.Destroy(material);
            else Object.DestroyImmediate(material);
        }
    }
}
