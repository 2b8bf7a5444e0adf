using System;
using System.Collections.Generic;
using System.Numerics;
using System.Runtime.InteropServices;

namespace Rill.Sph.Core
{
    /// <summary>One drain of Shaders/Emitters/Drains.hlsl, field for field.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct DrainVolume
    {
        public const float BoxKind = 0, SphereKind = 1;

        /// <summary>xyz: the centre; w: BoxKind or SphereKind.</summary>
        public Vector4 Centre;
        /// <summary>Box: half the edges; sphere: the radius in x.</summary>
        public Vector4 Extent;

        public static DrainVolume From(Drain d) => d.Shape == DrainShape.Sphere
            ? new DrainVolume { Centre = new Vector4(d.Center, SphereKind), Extent = new Vector4(d.Radius, 0, 0, 0) }
            : new DrainVolume { Centre = new Vector4(d.Center, BoxKind), Extent = new Vector4(d.Size / 2, 0) };
    }

    /// <summary>The cbuffer DrainConstants of Shaders/Emitters/Drains.hlsl, field for field.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct DrainConstants
    {
        public uint DrainCount;
        public uint DrainPadding0, DrainPadding1, DrainPadding2;
    }

    /// <summary>The drains of a scene on the GPU, read by the sorts' draining kernels.</summary>
    public sealed class DrainVolumes
    {
        readonly DrainVolume[] volumes;

        public DrainVolumes(SubstepContext context, IReadOnlyList<Drain> drains)
        {
            volumes = new DrainVolume[drains.Count];
            Buffer = context.Create(ComputeBufferKind.Structured, drains.Count, Marshal.SizeOf<DrainVolume>());
            Constants = context.Create(ComputeBufferKind.Constant, 1, Marshal.SizeOf<DrainConstants>());
            Constants.SetData(new[] { new DrainConstants { DrainCount = (uint)drains.Count } });
            for (int i = 0; i < drains.Count; i++)
                Move(i, drains[i]);
        }

        public IComputeBuffer Buffer { get; }
        public IComputeBuffer Constants { get; }

        /// <summary>Replaces drain i (a drain that moves); no allocation.</summary>
        public void Move(int i, Drain drain)
        {
            volumes[i] = DrainVolume.From(drain);
            Buffer.SetData(volumes);
        }
    }

    /// <summary>One emitter's share of a substep's emission: Shaders/Emitters/Emitters.compute, field for field.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct EmissionBatch
    {
        public Vector4 Velocity;
        public uint FirstSlot, Count, FirstId, FirstPoint;
        public uint PatternStart, PatternCount;
        public float Interval;
        public uint Padding0;
    }

    /// <summary>
    /// The emitters of a scene: each substep, the particles their schedules say are due since the last,
    /// appended on the GPU at slots [Count, Count + k) with new ids, before the sort. The CPU counts them
    /// from the schedule, so the live count needs no readback. Particles past the capacity are not emitted
    /// and are counted in Skipped; their points and times are used as if they were, so the rest keep theirs.
    /// </summary>
    public sealed class ParticleEmission
    {
        readonly IComputeShader shader;
        readonly int kernel;
        readonly ParticleBuffers particles;
        readonly Emitter[] emitters;
        readonly int[] patternStart, patternCount;
        readonly long[] emittedBy;
        readonly EmissionBatch[] batches;
        readonly IComputeBuffer batchBuffer;

        public ParticleEmission(SubstepContext context, IReadOnlyList<Emitter> emitters, float spacing, uint firstId)
        {
            particles = context.Particles;
            this.emitters = new Emitter[emitters.Count];
            patternStart = new int[emitters.Count];
            patternCount = new int[emitters.Count];
            emittedBy = new long[emitters.Count];
            batches = new EmissionBatch[emitters.Count];
            NextId = firstId;

            var points = new List<Vector4>();
            for (int e = 0; e < emitters.Count; e++)
            {
                this.emitters[e] = emitters[e];
                List<Vector3> pattern = emitters[e].Points(spacing);
                patternStart[e] = points.Count;
                patternCount[e] = pattern.Count;
                foreach (Vector3 p in pattern)
                    points.Add(new Vector4(p, 0));
            }

            shader = context.Device.LoadShader("Emitters");
            kernel = shader.FindKernel("EmitParticles");
            IComputeBuffer pointBuffer = context.Create(ComputeBufferKind.Structured, points.Count, 16);
            pointBuffer.SetData(points.ToArray());
            batchBuffer = context.Create(ComputeBufferKind.Structured, emitters.Count, Marshal.SizeOf<EmissionBatch>());
            shader.SetBuffer(kernel, "EmissionBatches", batchBuffer);
            shader.SetBuffer(kernel, "EmitterPoints", pointBuffer);
            shader.SetBuffer(kernel, "Positions", particles.Positions);
            shader.SetBuffer(kernel, "Velocities", particles.Velocities);
            shader.SetBuffer(kernel, "Ids", particles.Ids);
        }

        /// <summary>Particles emitted since the start.</summary>
        public long Emitted { get; private set; }

        /// <summary>Particles due that found no free slot below the capacity, since the start.</summary>
        public long Skipped { get; private set; }

        /// <summary>The id the next emitted particle gets: every particle ever emitted has its own.</summary>
        public uint NextId { get; private set; }

        /// <summary>True once every emitter has emitted all its window holds.</summary>
        public bool Finished
        {
            get
            {
                for (int e = 0; e < emitters.Length; e++)
                    if (emittedBy[e] < emitters[e].Total) return false;
                return true;
            }
        }

        /// <summary>Appends every particle due by simulated time t; returns how many, already added to particles.Count.</summary>
        public int Emit(double t)
        {
            int batchCount = 0, total = 0;
            for (int e = 0; e < emitters.Length; e++)
            {
                Emitter emitter = emitters[e];
                long due = emitter.DueBy(t), first = emittedBy[e];
                if (due <= first) continue;
                emittedBy[e] = due;
                int room = particles.Capacity - particles.Count - total;
                int k = (int)Math.Min(due - first, room);
                Skipped += due - first - k;
                if (k <= 0) continue;

                // Particle q was due at Start + (q + 1) / Rate.
                double interval = 1.0 / emitter.Rate;
                double lag = t - (emitter.Start + (first + 1) * interval);
                batches[batchCount++] = new EmissionBatch
                {
                    Velocity = new Vector4(emitter.StartVelocity, (float)lag),
                    FirstSlot = (uint)(particles.Count + total),
                    Count = (uint)k,
                    FirstId = NextId,
                    FirstPoint = (uint)(first % patternCount[e]),
                    PatternStart = (uint)patternStart[e],
                    PatternCount = (uint)patternCount[e],
                    Interval = (float)interval,
                };
                NextId += (uint)k;
                total += k;
            }
            if (total == 0) return 0;

            batchBuffer.SetData(batches);
            shader.SetInt("BatchCount", batchCount);
            shader.SetInt("EmittedCount", total);
            shader.Dispatch(kernel, SubstepContext.GroupsFor(total, shader, kernel), 1, 1);
            particles.Count += total;
            Emitted += total;
            return total;
        }
    }
}
