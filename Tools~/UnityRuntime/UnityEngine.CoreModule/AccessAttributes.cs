// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Collections.ReadOnlyAttribute.html
// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Collections.WriteOnlyAttribute.html
// A job may only read a [ReadOnly] container and only write a [WriteOnly] one; ScheduledJob enforces it.
using System;

namespace Unity.Collections
{
    [AttributeUsage(AttributeTargets.Field | AttributeTargets.Parameter | AttributeTargets.ReturnValue)]
    public sealed class ReadOnlyAttribute : Attribute { }

    [AttributeUsage(AttributeTargets.Field | AttributeTargets.Parameter | AttributeTargets.ReturnValue)]
    public sealed class WriteOnlyAttribute : Attribute { }
}
