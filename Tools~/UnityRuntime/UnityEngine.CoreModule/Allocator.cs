// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Collections.Allocator.html
namespace Unity.Collections
{
    public enum Allocator
    {
        Invalid = 0,
        None = 1,
        Temp = 2,
        TempJob = 3,
        Persistent = 4,
    }
}
