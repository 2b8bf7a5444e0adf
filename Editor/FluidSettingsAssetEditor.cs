using Rill.Sph.Core;
using UnityEditor;
using UnityEngine;

namespace Rill.Sph.Editor
{
    /// <summary>
    /// The settings as FluidSettings.Table declares them: each row's doc as its tooltip, a slider for a share (from 0
    /// to 1), only the block of the method in use; then the core's validation messages and the presets.
    /// </summary>
    [CustomEditor(typeof(FluidSettingsAsset))]
    sealed class FluidSettingsAssetEditor : UnityEditor.Editor
    {
        public override void OnInspectorGUI()
        {
            var asset = (FluidSettingsAsset)target;
            serializedObject.Update();
            foreach (Setting row in FluidSettings.Table.Rows)
            {
                SerializedProperty property = serializedObject.FindProperty(row.Key);
                if (row is BlockSetting block)
                {
                    if (block.ReadBy != null && block.ReadBy != asset.method) continue;
                    EditorGUILayout.LabelField(Label(row), EditorStyles.boldLabel);
                    EditorGUI.indentLevel++;
                    foreach (Setting inner in block.Table.Rows)
                        Draw(property.FindPropertyRelative(inner.Name), inner);
                    EditorGUI.indentLevel--;
                }
                else Draw(property, row);
            }
            serializedObject.ApplyModifiedProperties();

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

        static GUIContent Label(Setting row) => new GUIContent(ObjectNames.NicifyVariableName(row.Name), row.Doc);

        // A slider clamps what is typed into it: only for shares, where nothing outside the range means anything.
        static void Draw(SerializedProperty property, Setting row)
        {
            if (row is NumberSetting number && number.Range.Bounded && number.Range.Lower == 0 && number.Range.Upper == 1)
                EditorGUILayout.Slider(property, number.Range.Lower, number.Range.Upper, Label(row));
            else
                EditorGUILayout.PropertyField(property, Label(row));
        }
    }
}
