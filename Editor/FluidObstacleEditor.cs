using System;
using UnityEditor;
using UnityEngine;

namespace Rill.Sph.Editor
{
    /// <summary>The obstacle's fields and, for a Mesh Collider, the button that bakes its field.</summary>
    [CustomEditor(typeof(FluidObstacle))]
    sealed class FluidObstacleEditor : UnityEditor.Editor
    {
        public override void OnInspectorGUI()
        {
            DrawDefaultInspector();
            var obstacle = (FluidObstacle)target;
            var mesh = obstacle.GetComponent<MeshCollider>();
            if (mesh == null)
                return;

            FluidMeshField field = obstacle.MeshField;
            Vector3 scale = obstacle.transform.lossyScale;
            bool current = field != null && field.Field != null && field.Source == mesh.sharedMesh && field.BakedScale == scale;
            if (!current)
                EditorGUILayout.HelpBox("The fluid sees a Mesh Collider through its signed distance field: bake it for this mesh and scale.", MessageType.Warning);
            if (GUILayout.Button(current ? "Bake Mesh Field Again" : "Bake Mesh Field"))
                Bake(obstacle, mesh, field);
        }

        // Nodes half a particle spacing apart, reaching the kernel radius and two nodes beyond the mesh, so that every
        // particle near it reads the field inside the grid; the simulator's settings when it has them.
        static void Bake(FluidObstacle obstacle, MeshCollider mesh, FluidMeshField field)
        {
            FluidSimulator simulator = obstacle.GetComponentInParent<FluidSimulator>();
            Core.FluidSettings settings = simulator != null && simulator.Settings != null ? simulator.Settings.ToSettings() : new Core.FluidSettings();
            float spacing = 0.5f * settings.ParticleSpacing;
            bool created = field == null;
            if (created)
                field = ScriptableObject.CreateInstance<FluidMeshField>();
            try
            {
                field.Bake(mesh.sharedMesh, obstacle.transform.lossyScale, spacing, settings.SmoothingRadius + 2 * spacing);
            }
            catch (ArgumentException e)
            {
                Debug.LogError($"Fluid Obstacle '{obstacle.name}': {e.Message}", obstacle);
                return;
            }
            if (created)
                AssetDatabase.CreateAsset(field, AssetDatabase.GenerateUniqueAssetPath($"Assets/{obstacle.name} Fluid Field.asset"));
            EditorUtility.SetDirty(field);
            Undo.RecordObject(obstacle, "Bake Mesh Field");
            obstacle.MeshField = field;
            EditorUtility.SetDirty(obstacle);
        }
    }
}
