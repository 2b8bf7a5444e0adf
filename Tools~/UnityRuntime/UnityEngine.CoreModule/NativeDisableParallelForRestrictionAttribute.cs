// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Collections.NativeDisableParallelForRestrictionAttribute.html
// A parallel-for job may write any index of such a field, not only those it executes: the job then
// answers for the races itself (a scatter to distinct slots, atomics).
using System;

namespace Unity.Collections
{
    [AttributeUsage(AttributeTargets.Field)]
    public sealed class NativeDisableParallelForRestrictionAttribute : Attribute { }
}
