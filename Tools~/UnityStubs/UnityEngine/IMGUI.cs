// Base URL of the pages below: https://docs.unity3d.com/2022.3/Documentation/ScriptReference/
namespace UnityEngine
{
    // GUI.html (GUI.Label.html)
    public class GUI
    {
        public static void Label(Rect position, string text) => throw null;
    }

    // GUILayout.html (GUILayout.Button.html)
    public class GUILayout
    {
        public static bool Button(string text, params GUILayoutOption[] options) => throw null;
    }

    // GUIStyle.html
    public sealed class GUIStyle { }

    // GUILayoutOption.html
    public sealed class GUILayoutOption { }

    // GUIContent.html (GUIContent-ctor.html: text and tooltip)
    public class GUIContent
    {
        public GUIContent(string text, string tooltip) => throw null;
    }
}
