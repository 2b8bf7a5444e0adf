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
    // Shaders/Diagnostics/Statistics.compute on the CPU.
    static class Statistics
    {
        public const int Threads = 128, ParticlesPerBlock = 256, FinishThreads = 256, MaxBlocks = 16384;

        public static uint BlockCount(uint particles) => (particles + ParticlesPerBlock - 1) / ParticlesPerBlock;

        public static bool Finite(float4 v) => abs(v.x) < 3.0e38f && abs(v.y) < 3.0e38f && abs(v.z) < 3.0e38f && abs(v.w) < 3.0e38f;

        public static float4 Combine(float4 a, float4 o) => new float4(a.x + o.x, max(a.y, o.y), max(a.z, o.z), a.w + o.w);
    }

    [BurstCompile]
    struct ReduceStatistics : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> Positions, Velocities;
        [ReadOnly] public NativeArray<float> Densities;
        [NativeDisableParallelForRestriction] public NativeArray<float4> StatisticsBlocks;

        public void Execute(int thread)
        {
            uint particles = LiveCount[0], block = (uint)thread;
            if (block >= Statistics.BlockCount(particles)) return;

            uint first = block * Statistics.ParticlesPerBlock;
            uint last = min(first + Statistics.ParticlesPerBlock, particles);
            float4 sums = 0;
            float broken = 0;
            for (uint n = first; n < last; n++)
            {
                int i = (int)n;
                float4 x = Positions[i], v = Velocities[i];
                float compression = max(Densities[i] / FluidConstants.RestDensity - 1, 0.0f);
                if (!Statistics.Finite(x) || !Statistics.Finite(v) || !(compression < 3.0e38f))
                {
                    broken += 1;
                    continue;
                }
                float v2 = dot(v.xyz, v.xyz);
                sums.x += compression;
                sums.y = max(sums.y, compression);
                sums.z = max(sums.z, v2);
                sums.w += 0.5f * FluidConstants.ParticleMass * v2;
            }
            StatisticsBlocks[(int)(2 * block)] = sums;
            StatisticsBlocks[(int)(2 * block + 1)] = new float4(broken, 0, 0, 0);
        }
    }

    [BurstCompile]
    struct FinishStatistics : IJobParallelFor
    {
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> StatisticsBlocks;
        [NativeDisableParallelForRestriction] public NativeArray<float4> Statistics;

        public unsafe void Execute(int group)
        {
            float4* partialSums = stackalloc float4[Kernels.Statistics.FinishThreads];
            float* partialBroken = stackalloc float[Kernels.Statistics.FinishThreads];
            uint particles = LiveCount[0];
            uint blocks = Kernels.Statistics.BlockCount(particles);
            for (uint thread = 0; thread < Kernels.Statistics.FinishThreads; thread++)
            {
                float4 sums = 0;
                float broken = 0;
                for (uint b = thread; b < Kernels.Statistics.MaxBlocks; b += Kernels.Statistics.FinishThreads)
                {
                    if (b >= blocks) break;
                    sums = Kernels.Statistics.Combine(sums, StatisticsBlocks[(int)(2 * b)]);
                    broken += StatisticsBlocks[(int)(2 * b + 1)].x;
                }
                partialSums[thread] = sums;
                partialBroken[thread] = broken;
            }
            for (uint stride = Kernels.Statistics.FinishThreads / 2; stride > 0; stride >>= 1)
                for (uint thread = 0; thread < stride; thread++)
                {
                    partialSums[thread] = Kernels.Statistics.Combine(partialSums[thread], partialSums[thread + stride]);
                    partialBroken[thread] += partialBroken[thread + stride];
                }
            Statistics[0] = partialSums[0];
            Statistics[1] = new float4(partialBroken[0], particles, 0, 0);
        }
    }
}
