// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Collections.LowLevel.Unsafe.NativeArrayUnsafeUtility.html
// The address of a NativeArray's first element, for the atomics and pointer code of jobs; it bypasses
// the safety checks, as in Unity.
namespace Unity.Collections.LowLevel.Unsafe
{
    public static class NativeArrayUnsafeUtility
    {
        public static unsafe void* GetUnsafePtr<T>(NativeArray<T> nativeArray) where T : struct => nativeArray.Address;

        public static unsafe void* GetUnsafeReadOnlyPtr<T>(NativeArray<T> nativeArray) where T : struct => nativeArray.Address;
    }
}
