// The fields are the kernel's resources, set by name by BurstBinding when it is dispatched.
#pragma warning disable CS0649

using Rill.Sph.Core;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace Rill.Sph.Kernels
{
    // Shaders/Time/Frame.compute on the CPU: single-thread kernels (numthreads(1, 1, 1)), so every
    // written buffer is free of the parallel-for index restriction.
    static class Frame
    {
        public const int MaxSlots = 32, RulePerLive = 0, RuleOwned = 2;

        public static void WriteArguments(bool active, uint live, uint slotCount, NativeArray<uint4> argumentRules, NativeArray<uint> dispatchArguments)
        {
            for (uint s = 0; s < MaxSlots; s++)
            {
                if (s >= slotCount) break;
                uint4 rule = argumentRules[(int)s];
                uint x;
                if (rule.x == RuleOwned)
                {
                    if (active) continue;
                    x = 0;
                }
                else
                    x = rule.x == RulePerLive ? (live + rule.y - 1) / rule.y : rule.y;
                dispatchArguments[(int)(3 * s)] = active ? x : 0;
                dispatchArguments[(int)(3 * s + 1)] = math.max(rule.z, 1u);
                dispatchArguments[(int)(3 * s + 2)] = 1;
            }
        }
    }

    [BurstCompile]
    struct BeginFrame : IJobParallelFor
    {
        [ReadOnly] public NativeArray<uint4> ArgumentRules;
        [NativeDisableParallelForRestriction] public NativeArray<uint> LiveCount, DispatchArguments;
        [NativeDisableParallelForRestriction] public NativeArray<uint4> FrameState;
        [NativeDisableParallelForRestriction] public NativeArray<float4> StepClock;
        public uint SlotCount, FrameLengthBits, MaxCarryBits;

        public void Execute(int thread)
        {
            float length = math.asfloat(FrameLengthBits);
            float4 frame = StepClock[2];
            if (length >= 0)
            {
                float shortfall = frame.x >= 0 ? math.max(frame.x - frame.y, 0.0f) : 0.0f;
                float carry = math.min(shortfall, math.asfloat(MaxCarryBits));
                frame.z += shortfall - carry;
                length += carry;
            }
            StepClock[2] = new float4(length, 0, frame.z, 0);

            uint4 state = FrameState[0];
            state.x = 0;
            state.y = length != 0 ? 1u : 0u;
            FrameState[0] = state;
            Frame.WriteArguments(state.y != 0, LiveCount[0], SlotCount, ArgumentRules, DispatchArguments);
        }
    }

    [BurstCompile]
    struct CommitCount : IJobParallelFor
    {
        [ReadOnly] public NativeArray<uint4> ArgumentRules;
        [ReadOnly] public NativeArray<uint> PendingCount;
        [NativeDisableParallelForRestriction] public NativeArray<uint> LiveCount, DispatchArguments;
        public uint SlotCount;

        public void Execute(int thread)
        {
            LiveCount[0] = PendingCount[0];
            Frame.WriteArguments(true, LiveCount[0], SlotCount, ArgumentRules, DispatchArguments);
        }
    }

    [BurstCompile]
    struct CommitSortedCount : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<uint4> ArgumentRules;
        [ReadOnly] public NativeArray<uint> CellStarts;
        [NativeDisableParallelForRestriction] public NativeArray<uint> LiveCount, DispatchArguments;
        [NativeDisableParallelForRestriction] public NativeArray<uint4> FrameState;
        public uint SlotCount;

        public void Execute(int thread)
        {
            uint kept = CellStarts[(int)FluidConstants.CellCount];
            uint4 state = FrameState[0];
            state.w += LiveCount[0] - kept;
            FrameState[0] = state;
            LiveCount[0] = kept;
            Frame.WriteArguments(true, kept, SlotCount, ArgumentRules, DispatchArguments);
        }
    }

    [BurstCompile]
    struct EndSubstep : IJobParallelFor
    {
        [ReadOnly] public NativeArray<uint4> ArgumentRules;
        [ReadOnly] public NativeArray<float4> StepClock;
        [NativeDisableParallelForRestriction] public NativeArray<uint> LiveCount, DispatchArguments;
        [NativeDisableParallelForRestriction] public NativeArray<uint4> FrameState;
        public uint SlotCount;

        public void Execute(int thread)
        {
            float4 frame = StepClock[2];
            uint4 state = FrameState[0];
            state.x += 1;
            state.z += 1;
            bool active = frame.x < 0 || frame.x - frame.y > 1e-6f * frame.x;
            state.y = active ? 1u : 0u;
            FrameState[0] = state;
            Frame.WriteArguments(active, LiveCount[0], SlotCount, ArgumentRules, DispatchArguments);
        }
    }

    [BurstCompile]
    struct OpenArguments : IJobParallelFor
    {
        [ReadOnly] public NativeArray<uint4> ArgumentRules;
        [NativeDisableParallelForRestriction] public NativeArray<uint> LiveCount, DispatchArguments;
        public uint SlotCount;

        public void Execute(int thread) => Frame.WriteArguments(true, LiveCount[0], SlotCount, ArgumentRules, DispatchArguments);
    }

    [BurstCompile]
    struct WriteDrawArguments : IJobParallelFor
    {
        [NativeDisableParallelForRestriction] public NativeArray<uint> LiveCount;
        [NativeDisableParallelForRestriction] public NativeArray<DrawArgs> DrawArguments;
        public uint IndexCount, VerticesPerParticle;

        public void Execute(int thread)
        {
            uint live = LiveCount[0];
            bool indexed = IndexCount != 0;
            DrawArguments[0] = new DrawArgs
            {
                Count = indexed ? IndexCount : VerticesPerParticle * live,
                Instances = indexed ? live : 1u,
            };
        }
    }
}
