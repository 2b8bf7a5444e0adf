// com.unity.burst 1.8: https://docs.unity3d.com/Packages/com.unity.burst@1.8/api/Unity.Burst.BurstCompileAttribute.html
// Outside Unity there is no Burst compiler: a job marked with it runs as the plain C# it is,
// which is also what Unity does while Burst is disabled or still compiling.
using System;

namespace Unity.Burst
{
    [AttributeUsage(AttributeTargets.Class | AttributeTargets.Struct | AttributeTargets.Method | AttributeTargets.Assembly)]
    public class BurstCompileAttribute : Attribute
    {
        public bool CompileSynchronously { get; set; }
    }
}
