using UnityEditor;
using UnityEngine.Rendering;

namespace Rill.Sph.Editor
{
    /// <summary>The renderer's fields, with what the platform or the pipeline still needs for them.</summary>
    [CustomEditor(typeof(FluidRenderer))]
    sealed class FluidRendererEditor : UnityEditor.Editor
    {
        public override void OnInspectorGUI()
        {
            var renderer = (FluidRenderer)target;
            DrawDefaultInspector();

            string missing = FluidRenderer.MissingSupport;
            if (missing != null)
                EditorGUILayout.HelpBox($"This graphics device has no {missing}: the particles are not drawn.", MessageType.Warning);
            if (renderer.Mode == FluidRenderMode.Surface && GraphicsSettings.currentRenderPipeline != null)
                EditorGUILayout.HelpBox("With a render pipeline asset (URP), the surface is drawn by the Fluid Surface Feature: " +
                                        "add it to the renderer's Renderer Features.", MessageType.Info);
        }
    }
}
