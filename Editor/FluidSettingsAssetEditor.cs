using Rill.Sph.Core;
using UnityEditor;
using UnityEngine;

namespace Rill.Sph.Editor
{
    /// <summary>The settings with the core's validation messages and the presets.</summary>
    [CustomEditor(typeof(FluidSettingsAsset))]
    sealed class FluidSettingsAssetEditor : UnityEditor.Editor
    {
        public override void OnInspectorGUI()
        {
            var asset = (FluidSettingsAsset)target;
            DrawDefaultInspector();

            foreach (SettingsProblem problem in asset.Validate())
                EditorGUILayout.HelpBox(problem.ToString(), MessageType.Error);

            FluidSettings settings = asset.ToSettings();
            EditorGUILayout.HelpBox($"Stable fixed time step: up to {settings.StableTimeStep * 1000:0.###} ms. " +
                                    $"Particle mass: {settings.ParticleMass * 1000:0.###} g.", MessageType.Info);

            EditorGUILayout.BeginHorizontal();
            foreach (FluidPreset preset in new[] { FluidPreset.Water, FluidPreset.Honey, FluidPreset.Seed2003 })
                if (GUILayout.Button(ObjectNames.NicifyVariableName(preset.ToString())))
                {
                    Undo.RecordObject(asset, $"Apply {preset} preset");
                    asset.ApplyPreset(preset);
                    EditorUtility.SetDirty(asset);
                }
            EditorGUILayout.EndHorizontal();
        }
    }
}
