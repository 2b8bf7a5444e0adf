using System;
using System.Collections.Generic;
using Unity.Jobs;

namespace Unity.Collections
{
    /// <summary>
    /// The state every copy of one allocation shares, as Unity's AtomicSafetyHandle does: whether it
    /// was disposed, and which scheduled jobs not yet completed read or write it. Unity's safety
    /// system throws where this throws: a main-thread access that races a job, a job scheduled
    /// without a dependency on the job it races, a dispose under a running job.
    /// </summary>
    sealed class ContainerSafety
    {
        ScheduledJob writer;
        // Only those since the last writer: that writer depended on every earlier reader.
        readonly List<ScheduledJob> readers = new List<ScheduledJob>();

        public ContainerSafety(string name, Allocator allocator)
        {
            Name = name;
            Allocator = allocator;
        }

        public string Name { get; }
        public Allocator Allocator { get; }
        public bool Disposed { get; private set; }

        public void CheckMainThreadAccess(bool write)
        {
            if (writer != null)
                throw new InvalidOperationException(
                    $"The previously scheduled job {writer.Name} writes to the {Name}. You must call JobHandle.Complete() on the job {writer.Name}, before you can {(write ? "write to" : "read from")} the {Name} safely.");
            if (write && readers.Count > 0)
                throw new InvalidOperationException(
                    $"The previously scheduled job {readers[0].Name} reads from the {Name}. You must call JobHandle.Complete() on the job {readers[0].Name}, before you can write to the {Name} safely.");
        }

        public void Dispose()
        {
            ScheduledJob user = writer ?? (readers.Count > 0 ? readers[0] : null);
            if (user != null)
                throw new InvalidOperationException(
                    $"The previously scheduled job {user.Name} uses the {Name}. You must call JobHandle.Complete() on the job {user.Name}, before you can deallocate the {Name} safely.");
            Disposed = true;
        }

        public void CheckSchedule(ScheduledJob job, string field, bool writes, JobHandle dependsOn)
        {
            if (writer != null && !dependsOn.Includes(writer))
                throw new InvalidOperationException(
                    $"The previously scheduled job {writer.Name} writes to the {Name}. You are trying to schedule a new job {job.Name}, which {(writes ? "writes to" : "reads from")} the same {Name} (via {job.Name}.{field}). To guarantee safety, you must include {writer.Name} as a dependency of the newly scheduled job.");
            if (!writes)
                return;
            foreach (ScheduledJob reader in readers)
                if (!dependsOn.Includes(reader))
                    throw new InvalidOperationException(
                        $"The previously scheduled job {reader.Name} reads from the {Name}. You are trying to schedule a new job {job.Name}, which writes to the same {Name} (via {job.Name}.{field}). To guarantee safety, you must include {reader.Name} as a dependency of the newly scheduled job.");
        }

        public void Register(ScheduledJob job, bool writes)
        {
            if (writes)
            {
                writer = job;
                readers.Clear();
            }
            else
            {
                readers.Add(job);
            }
        }

        public void Release(ScheduledJob job)
        {
            if (writer == job)
                writer = null;
            readers.Remove(job);
        }
    }
}
