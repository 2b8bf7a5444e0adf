using System;
using System.Collections.Generic;
using System.Runtime.ExceptionServices;
using Unity.Collections;

namespace Unity.Jobs
{
    /// <summary>
    /// A scheduled job. It runs when its handle, or that of a job depending on it, is completed:
    /// one order Unity's scheduler may also choose, so code that is correct in Unity is correct here,
    /// and the safety checks catch the code that only works because of the order.
    /// </summary>
    sealed class ScheduledJob
    {
        readonly Action<ScheduledJob> run;
        readonly List<ContainerSafety> uses = new List<ContainerSafety>();
        bool done;

        ScheduledJob(string name, ScheduledJob dependency, Action<ScheduledJob> run)
        {
            Name = name;
            Dependency = dependency;
            this.run = run;
        }

        public string Name { get; }
        public ScheduledJob Dependency { get; private set; }

        public static JobHandle Schedule(string name, object jobData, JobFields fields, JobHandle dependsOn, Action<ScheduledJob> run)
        {
            var job = new ScheduledJob(name, dependsOn.Job, run);
            var seen = new Dictionary<ContainerSafety, (string field, bool writes)>();
            var containers = new List<(ContainerSafety safety, bool writes)>();
            foreach (var (field, container, writes) in fields.Containers(jobData))
            {
                if (!container.IsCreated)
                    throw new InvalidOperationException($"{name}.{field}: the container has not been assigned or constructed. All containers must be valid when scheduling a job.");
                ContainerSafety safety = container.Safety;
                if (safety.Disposed)
                    throw new InvalidOperationException($"{name}.{field}: the {safety.Name} has been deallocated. All containers must be valid when scheduling a job.");
                if (safety.Allocator == Allocator.Temp)
                    throw new InvalidOperationException($"{name}.{field}: the {safety.Name} is allocated with Temp memory, which jobs cannot use: allocate it with TempJob or Persistent.");
                if (seen.TryGetValue(safety, out var other) && (writes || other.writes))
                    throw new InvalidOperationException($"{name}.{field} and {name}.{other.field} are the same {safety.Name}: a container a job writes may appear in one of its fields only.");
                seen[safety] = (field, writes);
                safety.CheckSchedule(job, field, writes, dependsOn);
                containers.Add((safety, writes));
            }
            foreach (var (safety, writes) in containers)
            {
                safety.Register(job, writes);
                job.uses.Add(safety);
            }
            return new JobHandle { Job = job };
        }

        // Unity logs an exception thrown in a job and still runs the jobs after it; here they run
        // too, and the first exception then reaches the caller of Complete, so that a test fails on it.
        public void Complete()
        {
            long begun = StandInAllocations.Begin();
            var pending = new Stack<ScheduledJob>();
            for (ScheduledJob j = this; j != null && !j.done; j = j.Dependency)
                pending.Push(j);
            ExceptionDispatchInfo first = null;
            while (pending.Count > 0)
            {
                Exception e = pending.Pop().Execute();
                if (e != null && first == null)
                    first = ExceptionDispatchInfo.Capture(e);
            }
            StandInAllocations.End(begun);
            first?.Throw();
        }

        Exception Execute()
        {
            try
            {
                run(this);
                return null;
            }
            catch (AggregateException e) when (e.InnerExceptions.Count > 0)
            {
                return e.InnerExceptions[0];
            }
            catch (Exception e)
            {
                return e;
            }
            finally
            {
                done = true;
                foreach (ContainerSafety safety in uses)
                    safety.Release(this);
                // Nothing still pending can lie behind a completed job; this ends every walk here.
                Dependency = null;
            }
        }
    }
}
