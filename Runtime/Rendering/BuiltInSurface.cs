using System.Collections.Generic;
using UnityEngine;
using UnityEngine.Rendering;

namespace Rill.Sph
{
    /// <summary>
    /// The Built-in pipeline's hook for the Surface mode: one command buffer per camera, after the
    /// transparent objects, re-recorded before each camera renders. URP uses FluidSurfaceFeature instead.
    /// </summary>
    static class BuiltInSurface
    {
        const CameraEvent Event = CameraEvent.AfterForwardAlpha;
        static readonly Dictionary<Camera, CommandBuffer> buffers = new Dictionary<Camera, CommandBuffer>();
        static bool hooked;

        public static bool IsBuiltIn => GraphicsSettings.currentRenderPipeline == null;

        public static void Hook()
        {
            if (hooked || !IsBuiltIn) return;
            Camera.onPreRender += Record;
            hooked = true;
        }

        /// <summary>Takes the buffers off every camera once no renderer draws a surface.</summary>
        public static void Unhook()
        {
            if (!hooked || FluidRenderer.SurfaceRenderers.Count > 0) return;
            Camera.onPreRender -= Record;
            foreach (var pair in buffers)
            {
                if (pair.Key != null) pair.Key.RemoveCommandBuffer(Event, pair.Value);
                pair.Value.Release();
            }
            buffers.Clear();
            hooked = false;
        }

        static void Record(Camera camera)
        {
            if (!buffers.TryGetValue(camera, out CommandBuffer cmd))
            {
                cmd = new CommandBuffer { name = "Rill Fluid Surface" };
                camera.AddCommandBuffer(Event, cmd);
                buffers.Add(camera, cmd);
            }
            // The surface hides behind what the scene's depth puts in front of it.
            camera.depthTextureMode |= DepthTextureMode.Depth;
            cmd.Clear();
            foreach (FluidRenderer renderer in FluidRenderer.SurfaceRenderers)
                renderer.RecordSurface(cmd, BuiltinRenderTextureType.CameraTarget, camera.pixelWidth, camera.pixelHeight);
        }
    }
}
