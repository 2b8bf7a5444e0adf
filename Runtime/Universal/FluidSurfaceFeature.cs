using UnityEngine;
using UnityEngine.Rendering;
using UnityEngine.Rendering.Universal;

namespace Rill.Sph.Universal
{
    /// <summary>
    /// URP's hook for FluidRenderer's Surface mode: add it to the Universal Renderer asset's renderer
    /// features. Before post-processing, it draws every FluidRenderer in Surface mode into the camera's
    /// colour target (FluidSurfacePass). Compiled only where URP is installed (asmdef version define).
    /// </summary>
    public sealed class FluidSurfaceFeature : ScriptableRendererFeature
    {
        [Tooltip("When in the frame the liquid is drawn; before post-processing, so that bloom and tonemapping apply to it.")]
        [SerializeField] RenderPassEvent passEvent = RenderPassEvent.BeforeRenderingPostProcessing;

        SurfacePass pass;

        public override void Create() => pass = new SurfacePass { renderPassEvent = passEvent };

        public override void AddRenderPasses(ScriptableRenderer renderer, ref RenderingData renderingData)
        {
            if (FluidRenderer.SurfaceRenderers.Count == 0) return;
            // The surface hides behind what the scene's depth (_CameraDepthTexture) puts in front of it.
            pass.ConfigureInput(ScriptableRenderPassInput.Depth);
            renderer.EnqueuePass(pass);
        }

        sealed class SurfacePass : ScriptableRenderPass
        {
            public override void Execute(ScriptableRenderContext context, ref RenderingData renderingData)
            {
                Camera camera = renderingData.cameraData.camera;
                CommandBuffer cmd = CommandBufferPool.Get("Rill Fluid Surface");
                RenderTargetIdentifier target = renderingData.cameraData.renderer.cameraColorTargetHandle;
                foreach (FluidRenderer renderer in FluidRenderer.SurfaceRenderers)
                    renderer.RecordSurface(cmd, target, camera.pixelWidth, camera.pixelHeight);
                context.ExecuteCommandBuffer(cmd);
                CommandBufferPool.Release(cmd);
            }
        }
    }
}
