using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Reflection;
using Unity.Collections;

namespace Unity.Jobs
{
    /// <summary>The native containers of one job struct type and the access each field declares.</summary>
    sealed class JobFields
    {
        static readonly ConcurrentDictionary<Type, JobFields> known = new ConcurrentDictionary<Type, JobFields>();

        readonly List<(FieldInfo field, JobAccess access, bool anyIndex)> containers = new List<(FieldInfo, JobAccess, bool)>();

        public static JobFields Of(Type job) => known.GetOrAdd(job, t => new JobFields(t));

        JobFields(Type job)
        {
            foreach (FieldInfo field in job.GetFields(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic))
            {
                if (typeof(IJobContainer).IsAssignableFrom(field.FieldType))
                {
                    JobAccess access = field.IsDefined(typeof(ReadOnlyAttribute)) ? JobAccess.ReadOnly
                        : field.IsDefined(typeof(WriteOnlyAttribute)) ? JobAccess.WriteOnly
                        : JobAccess.ReadWrite;
                    containers.Add((field, access, field.IsDefined(typeof(NativeDisableParallelForRestrictionAttribute))));
                }
                else
                {
                    CheckValueType(field.FieldType, $"{job.Name}.{field.Name}");
                }
            }
        }

        // Jobs run on other threads and, under Burst, in native code: Unity refuses a job that holds a reference.
        static void CheckValueType(Type type, string path)
        {
            if (!type.IsValueType)
                throw new InvalidOperationException($"{path} is not a value type. Job structs may not contain any reference types.");
            if (type.IsPrimitive || type.IsEnum)
                return;
            foreach (FieldInfo field in type.GetFields(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic))
                CheckValueType(field.FieldType, $"{path}.{field.Name}");
        }

        public IEnumerable<(string name, IJobContainer container, bool writes)> Containers(object job)
        {
            foreach (var (field, access, _) in containers)
                yield return (field.Name, (IJobContainer)field.GetValue(job), access != JobAccess.ReadOnly);
        }

        /// <summary>The boxed job with each container replaced by a copy that may write indices [min, max] only.</summary>
        public object ForJob(string jobName, object job, int min, int max)
        {
            foreach (var (field, access, anyIndex) in containers)
            {
                var container = (IJobContainer)field.GetValue(job);
                bool restricted = access != JobAccess.ReadOnly && !anyIndex;
                int last = Math.Min(max, container.Length - 1);
                field.SetValue(job, container.ForJob(jobName, access, restricted ? min : 0, restricted ? last : container.Length - 1));
            }
            return job;
        }
    }
}
