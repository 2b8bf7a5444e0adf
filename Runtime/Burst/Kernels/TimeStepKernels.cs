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
    // Shaders/Time/TimeStep.compute on the CPU.
    static class TimeStep
    {
        public const int Threads = 128, ParticlesPerBlock = 256, MaxBlocks = 16384, ChooseThreads = 256;

        public static uint BlockCount(uint particles) => (particles + ParticlesPerBlock - 1) / ParticlesPerBlock;

        public static float Closing(in FluidConstants c, float v, float below, float above)
        {
            float closing = 0;
            if (below < c.SmoothingRadius)
                closing = max(closing, -v / (2 * below + c.ParticleSpacing));
            if (above < c.SmoothingRadius)
                closing = max(closing, v / (2 * above + c.ParticleSpacing));
            return closing;
        }
    }

    [BurstCompile]
    struct ReduceMotion : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> SortedPositions, SortedVelocities, Forces;
        [ReadOnly] public NativeArray<float> Densities;
        public NativeArray<float4> MotionMaxima;

        public void Execute(int thread)
        {
            ref FluidConstants c = ref FluidConstants;
            uint particles = LiveCount[0];
            uint block = (uint)thread;
            if (block >= TimeStep.BlockCount(particles)) return;

            uint first = block * TimeStep.ParticlesPerBlock;
            uint last = min(first + TimeStep.ParticlesPerBlock, particles);
            float v2 = 0, a2 = 0, closing = 0;
            for (uint n = first; n < last; n++)
            {
                int i = (int)n;
                float3 v = SortedVelocities[i].xyz;
                float3 a = Forces[i].xyz / Densities[i] + Hlsl.xyz(c.Gravity);
                v2 = max(v2, dot(v, v));
                a2 = max(a2, dot(a, a));
                if (c.WallStepLimit != 0)
                {
                    float3 x = SortedPositions[i].xyz;
                    float3 below = max(x - Hlsl.xyz(c.BoxMin), 0.0f), above = max(Hlsl.xyz(c.BoxMax) - x, 0.0f);
                    closing = max(closing, max(TimeStep.Closing(c, v.x, below.x, above.x), max(TimeStep.Closing(c, v.y, below.y, above.y), TimeStep.Closing(c, v.z, below.z, above.z))));
                }
            }
            MotionMaxima[thread] = new float4(v2, a2, closing, 0);
        }
    }

    [BurstCompile]
    struct ChooseTimeStep : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> MotionMaxima;
        [NativeDisableParallelForRestriction] public NativeArray<float4> StepClock;
        [NativeDisableParallelForRestriction] public NativeArray<uint> PressureAccelerationPeak;

        public unsafe void Execute(int group)
        {
            ref FluidConstants c = ref FluidConstants;
            float3* blockMaxima = stackalloc float3[TimeStep.ChooseThreads];
            uint blocks = TimeStep.BlockCount(LiveCount[0]);
            for (uint thread = 0; thread < TimeStep.ChooseThreads; thread++)
            {
                float3 m = 0;
                for (uint b = thread; b < TimeStep.MaxBlocks; b += TimeStep.ChooseThreads)
                {
                    if (b >= blocks) break;
                    m = max(m, MotionMaxima[(int)b].xyz);
                }
                blockMaxima[thread] = m;
            }
            for (uint stride = TimeStep.ChooseThreads / 2; stride > 0; stride >>= 1)
                for (uint thread = 0; thread < stride; thread++)
                    blockMaxima[thread] = max(blockMaxima[thread], blockMaxima[thread + stride]);

            float v2 = blockMaxima[0].x, a2 = max(blockMaxima[0].y, asfloat(PressureAccelerationPeak[0])), closing = blockMaxima[0].z;
            PressureAccelerationPeak[0] = 0;
            float dt = c.TimeStep;
            if (c.AdaptiveStep != 0)
            {
                dt = min(dt, c.ViscousTimeLimit);
                if (c.SoundSpeed + v2 > 0)
                    dt = min(dt, c.CourantNumber * c.CourantLength / (c.SoundSpeed + sqrt(v2)));
                if (a2 > 0)
                    dt = min(dt, c.CourantNumber * sqrt(0.5f * c.CourantLength / sqrt(a2)));
                if (closing > 0)
                    dt = min(dt, c.CourantNumber / closing);
            }

            float4 frame = StepClock[2];
            if (c.AdaptiveStep != 0 && frame.x >= 0)
            {
                float left = max(frame.x - frame.y, 0.0f);
                if (dt >= left)
                    dt = left;
                else if (2 * dt > left)
                    dt = 0.5f * left;
            }
            frame.y += dt;
            StepClock[2] = frame;

            // Kahan summation, as the kernel's `precise` lines: C# neither reassociates nor contracts float arithmetic.
            float4 clock = StepClock[0];
            float y = dt - clock.z;
            float t = clock.y + y;
            float compensation = (t - clock.y) - y;
            clock.z = compensation;
            clock.y = t;
            clock.x = dt;
            clock.w += 1;
            StepClock[0] = clock;

            float4 range = StepClock[1];
            StepClock[1] = new float4(clock.w > 1 ? min(range.x, dt) : dt, max(range.y, dt), 0, 0);
        }
    }
}
