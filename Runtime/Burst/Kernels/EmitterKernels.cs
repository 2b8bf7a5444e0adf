// The fields are the kernel's resources, set by name by BurstBinding when it is dispatched.
#pragma warning disable CS0649

using Rill.Sph.Core;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;
using static Unity.Mathematics.math;

namespace Rill.Sph.Kernels
{
    // Shaders/Emitters/Emitters.compute on the CPU.
    static class Emitters
    {
        public const int Threads = 64, MaxEmitters = 16;

        // Emitter.DueBy: the particles due by time t, the one numbered q at start + (q + 1) / rate.
        public static uint DueBy(in EmitterSchedule e, float time, float compensation)
        {
            float since = min((time - e.Window.X) - compensation, e.Window.Y - e.Window.X);
            if (!(since > 0)) return 0;
            return (uint)floor(since * e.Window.Z * (1 + 1e-6f));
        }
    }

    [BurstCompile]
    struct PlanEmission : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public uint EmitterCount, EmitSlot;
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<EmitterSchedule> EmitterSchedules;
        [ReadOnly] public NativeArray<float4> StepClock;
        [NativeDisableParallelForRestriction] public NativeArray<EmissionBatch> EmissionBatches;
        [NativeDisableParallelForRestriction] public NativeArray<uint4> EmitterState;
        [NativeDisableParallelForRestriction] public NativeArray<uint> PendingCount, DispatchArguments;

        public void Execute(int thread)
        {
            float4 clock = StepClock[0];
            uint live = LiveCount[0];
            uint4 state = EmitterState[0];
            uint total = 0, batches = 0;
            for (uint e = 0; e < Emitters.MaxEmitters; e++)
            {
                if (e >= EmitterCount) break;
                EmitterSchedule schedule = EmitterSchedules[(int)e];
                uint due = Emitters.DueBy(schedule, clock.y, clock.z);
                uint first = EmitterState[(int)(1 + e)].x;
                if (due <= first) continue;
                EmitterState[(int)(1 + e)] = new uint4(due, 0, 0, 0);
                uint k = min(due - first, FluidConstants.Capacity - live - total);
                state.z = min(state.z + (due - first - k), 0xFFFFFFFFu);
                if (k == 0) continue;

                float lag = (clock.y - (schedule.Window.X + (first + 1) * schedule.Window.W)) - clock.z;
                EmissionBatches[(int)batches] = new EmissionBatch
                {
                    Velocity = new System.Numerics.Vector4(schedule.Velocity.X, schedule.Velocity.Y, schedule.Velocity.Z, lag),
                    FirstSlot = live + total,
                    Count = k,
                    FirstId = state.x,
                    FirstPoint = first % schedule.PatternCount,
                    PatternStart = schedule.PatternStart,
                    PatternCount = schedule.PatternCount,
                    Interval = schedule.Window.W,
                    Padding0 = 0,
                };
                batches++;
                state.x += k;
                total += k;
            }
            state.y += total;
            state.w = batches;
            EmitterState[0] = state;
            PendingCount[0] = live + total;
            DispatchArguments[(int)(3 * EmitSlot)] = (total + Emitters.Threads - 1) / Emitters.Threads;
            DispatchArguments[(int)(3 * EmitSlot + 1)] = 1;
            DispatchArguments[(int)(3 * EmitSlot + 2)] = 1;
        }
    }

    [BurstCompile]
    struct EmitParticles : IJobParallelFor
    {
        [ReadOnly] public NativeArray<EmissionBatch> EmissionBatches;
        [ReadOnly] public NativeArray<uint4> EmitterState;
        [ReadOnly] public NativeArray<float4> EmitterPoints;
        [NativeDisableParallelForRestriction] public NativeArray<float4> Positions, Velocities;
        [NativeDisableParallelForRestriction] public NativeArray<uint> Ids;

        public void Execute(int thread)
        {
            uint batchCount = EmitterState[0].w;
            uint slot = EmissionBatches[0].FirstSlot + (uint)thread;
            int b = 0;
            for (int c = 1; c < Emitters.MaxEmitters; c++)
            {
                if (c < batchCount)
                {
                    if (EmissionBatches[c].FirstSlot <= slot)
                        b = c;
                }
            }
            EmissionBatch batch = EmissionBatches[b];
            uint k = slot - batch.FirstSlot;
            if (k >= batch.Count) return;

            float3 velocity = Hlsl.xyz(batch.Velocity);
            float lag = batch.Velocity.W - k * batch.Interval;
            float3 x = EmitterPoints[(int)(batch.PatternStart + (batch.FirstPoint + k) % batch.PatternCount)].xyz + velocity * lag;
            Positions[(int)slot] = new float4(x, 0);
            Velocities[(int)slot] = new float4(velocity, 0);
            Ids[(int)slot] = batch.FirstId + k;
        }
    }
}
