// Signature stubs of the UnityEditor API the editor code uses. Base URL of the pages below:
// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/
using System;
using UnityEngine;
using Object = UnityEngine.Object;

namespace UnityEditor
{
    // Editor.html
    public class Editor : ScriptableObject
    {
        public Object target { get => throw null; set => throw null; }
        public virtual void OnInspectorGUI() => throw null;
        public bool DrawDefaultInspector() => throw null;
        public virtual bool RequiresConstantRepaint() => throw null;
        public SerializedObject serializedObject => throw null;
    }

    // SerializedObject.html
    public class SerializedObject
    {
        public SerializedProperty FindProperty(string propertyPath) => throw null;
        public void Update() => throw null;
        public bool ApplyModifiedProperties() => throw null;
    }

    // SerializedProperty.html
    public class SerializedProperty
    {
        public Object objectReferenceValue { get => throw null; set => throw null; }
        public SerializedProperty FindPropertyRelative(string relativePropertyPath) => throw null;
    }

    // CustomEditor.html: not sealed (CustomEditorForRenderPipelineAttribute derives from it), no AttributeUsage.
    public class CustomEditor : Attribute
    {
        public CustomEditor(Type inspectedType) => throw null;
    }

    // MessageType.html
    public enum MessageType { Info = 1, Warning = 2, Error = 3 }

    // EditorGUILayout.html
    public sealed class EditorGUILayout
    {
        public static void HelpBox(string message, MessageType type) => throw null;
        public static void Space() => throw null;
        public static void LabelField(string label, GUIStyle style, params GUILayoutOption[] options) => throw null;
        public static void LabelField(string label, string label2, params GUILayoutOption[] options) => throw null;
        public static void LabelField(GUIContent label, GUIStyle style, params GUILayoutOption[] options) => throw null;
        public static bool PropertyField(SerializedProperty property, GUIContent label, params GUILayoutOption[] options) => throw null;
        public static void Slider(SerializedProperty property, float leftValue, float rightValue, GUIContent label, params GUILayoutOption[] options) => throw null;
        public static Rect BeginHorizontal(params GUILayoutOption[] options) => throw null;
        public static void EndHorizontal() => throw null;
    }

    // EditorGUI.html (EditorGUI-indentLevel.html)
    public sealed class EditorGUI
    {
        public static int indentLevel { get => throw null; set => throw null; }
    }

    // EditorStyles.html (EditorStyles-boldLabel.html)
    public sealed class EditorStyles
    {
        public static GUIStyle boldLabel => throw null;
    }

    // ObjectNames.html (ObjectNames.NicifyVariableName.html)
    public sealed class ObjectNames
    {
        public static string NicifyVariableName(string name) => throw null;
    }

    // Undo.html
    public class Undo
    {
        public static void RecordObject(Object objectToUndo, string name) => throw null;
        public static void RegisterCreatedObjectUndo(Object objectToUndo, string name) => throw null;
    }

    // EditorUtility.html (EditorUtility.SetDirty.html)
    public sealed class EditorUtility
    {
        public static void SetDirty(Object target) => throw null;
    }

    // MenuItem.html
    [AttributeUsage(AttributeTargets.Method, AllowMultiple = true)]
    public sealed class MenuItem : Attribute
    {
        public MenuItem(string itemName, bool isValidateFunction, int priority) => throw null;
    }

    // MenuCommand.html: context is a field.
    public sealed class MenuCommand
    {
        public Object context;
        // One of Unity's two constructors; declared so that the stub has no parameterless one.
        public MenuCommand(Object inContext) => throw null;
    }

    // AssetDatabase.html (LoadAssetAtPath, GetAssetPath, GenerateUniqueAssetPath, CopyAsset)
    public sealed class AssetDatabase
    {
        public static T LoadAssetAtPath<T>(string assetPath) where T : Object => throw null;
        public static string GetAssetPath(Object assetObject) => throw null;
        public static string GenerateUniqueAssetPath(string path) => throw null;
        public static bool CopyAsset(string path, string newPath) => throw null;
        public static void CreateAsset(Object asset, string path) => throw null;
    }

    // PrefabUtility.html (PrefabUtility.InstantiatePrefab.html)
    public sealed class PrefabUtility
    {
        public static Object InstantiatePrefab(Object assetComponentOrGameObject) => throw null;
    }

    // GameObjectUtility.html (GameObjectUtility.SetParentAndAlign.html)
    public sealed class GameObjectUtility
    {
        public static void SetParentAndAlign(GameObject child, GameObject parent) => throw null;
    }

    // Selection.html (Selection-activeObject.html, Selection-objects.html)
    public sealed class Selection
    {
        public static Object activeObject { get => throw null; set => throw null; }
        public static Object[] objects { get => throw null; set => throw null; }
    }

    // GizmoType.html: a plain enum in the engine (no [Flags]); NonSelected is 32, not 2.
    public enum GizmoType { Pickable = 1, Selected = 4, NonSelected = 32 }

    // DrawGizmo.html: declared without an AttributeUsage.
    public sealed class DrawGizmo : Attribute
    {
        public DrawGizmo(GizmoType gizmo) => throw null;
    }
}
