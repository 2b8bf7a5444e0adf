// Signature stubs of the SRP Core types the URP renderer feature uses (com.unity.render-pipelines.core 14,
// the version Unity 2022.3 ships with URP 14); nothing here runs.
namespace UnityEngine.Rendering
{
    // RTHandle (Core 14 API: RTHandle converts implicitly to RenderTargetIdentifier)
    public class RTHandle
    {
        public static implicit operator RenderTargetIdentifier(RTHandle handle) => throw null;
    }

    // CommandBufferPool
    public static class CommandBufferPool
    {
        public static CommandBuffer Get(string name) => throw null;
        public static void Release(CommandBuffer buffer) => throw null;
    }
}
