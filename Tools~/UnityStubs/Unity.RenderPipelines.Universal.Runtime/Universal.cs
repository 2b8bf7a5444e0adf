// Signature stubs of the URP 14 types FluidSurfaceFeature uses (the renderer-feature API of Unity 2022.3:
// ScriptableRendererFeature, ScriptableRenderPass.Execute, cameraColorTargetHandle); nothing here runs.
namespace UnityEngine.Rendering.Universal
{
    public enum RenderPassEvent
    {
        BeforeRenderingTransparents = 450,
        AfterRenderingTransparents = 500,
        BeforeRenderingPostProcessing = 550,
    }

    public abstract class ScriptableRendererFeature : ScriptableObject
    {
        public abstract void Create();
        public abstract void AddRenderPasses(ScriptableRenderer renderer, ref RenderingData renderingData);
    }

    [System.Flags]
    public enum ScriptableRenderPassInput { None = 0, Depth = 1 }

    public abstract class ScriptableRenderPass
    {
        public RenderPassEvent renderPassEvent { get => throw null; set => throw null; }
        public void ConfigureInput(ScriptableRenderPassInput passInput) => throw null;
        public abstract void Execute(ScriptableRenderContext context, ref RenderingData renderingData);
    }

    public abstract class ScriptableRenderer
    {
        public RTHandle cameraColorTargetHandle => throw null;
        public void EnqueuePass(ScriptableRenderPass pass) => throw null;
    }

    public struct RenderingData
    {
        public CameraData cameraData;
    }

    public struct CameraData
    {
        public Camera camera;
        public ScriptableRenderer renderer;
    }
}
