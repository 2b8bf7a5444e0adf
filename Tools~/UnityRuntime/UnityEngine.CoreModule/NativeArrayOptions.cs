// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Collections.NativeArrayOptions.html
namespace Unity.Collections
{
    public enum NativeArrayOptions
    {
        UninitializedMemory = 0,
        ClearMemory = 1,
    }
}
