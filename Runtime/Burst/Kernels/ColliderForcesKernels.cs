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
    // Shaders/Boundaries/ColliderForces.compute on the CPU: what the fluid gives each collider over a Dfsph substep.
    static class ColliderForces
    {
        public const int Threads = 128, MaxGroups = 32768;

        public static uint ParticleGroups(uint particles) => (particles + Threads - 1) / Threads;

        /// <summary>SumOverGroup: the tree over the group's threads, one phase per barrier.</summary>
        public static unsafe void SumOverGroup(float3* impulses, float3* moments)
        {
            for (uint stride = Threads / 2; stride > 0; stride >>= 1)
                for (uint thread = 0; thread < stride; thread++)
                {
                    impulses[thread] += impulses[thread + stride];
                    moments[thread] += moments[thread + stride];
                }
        }
    }

    /// <summary>Groups along x cover the particles, along y the colliders: Execute(g) is group (g % ThreadGroupsX, g / ThreadGroupsX).</summary>
    [BurstCompile]
    struct SumColliderImpulses : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        public uint ThreadGroupsX;
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> SortedPositions, SortedVelocities, StepClock, Colliders;
        [ReadOnly] public NativeArray<float> DivergencePressures, ColliderDistances;
        [NativeDisableParallelForRestriction] public NativeArray<float4> ImpulseSums;

        public unsafe void Execute(int flat)
        {
            ref FluidConstants c = ref FluidConstants;
            uint groupX = (uint)flat % ThreadGroupsX, k = (uint)flat / ThreadGroupsX, particles = LiveCount[0];
            float3* impulses = stackalloc float3[ColliderForces.Threads];
            float3* moments = stackalloc float3[ColliderForces.Threads];
            for (uint thread = 0; thread < ColliderForces.Threads; thread++)
            {
                uint i = groupX * ColliderForces.Threads + thread;
                float3 impulse = 0, moment = 0;
                if (i < particles)
                {
                    float4 xi = SortedPositions[(int)i];
                    float3 share = Kernels.Colliders.GradientShare(c, Colliders, ColliderDistances, xi.xyz, k, out float3 surface);
                    float dt = StepClock[0].x;
                    impulse = c.ParticleMass * (DivergencePressures[(int)i] + dt * xi.w) * share;
                    float3 contact = Kernels.Colliders.Contact(c, Colliders, ColliderDistances, xi.xyz, SortedVelocities[(int)i].xyz, dt, out uint touched);
                    if (touched == k + 1)
                        impulse -= c.ParticleMass * contact;
                    moment = cross(surface - Collider.Load(Colliders, k).center, impulse);
                }
                impulses[thread] = impulse;
                moments[thread] = moment;
            }
            ColliderForces.SumOverGroup(impulses, moments);
            int at = (int)(2 * (k * ColliderForces.ParticleGroups(particles) + groupX));
            ImpulseSums[at] = new float4(impulses[0], 0);
            ImpulseSums[at + 1] = new float4(moments[0], 0);
        }
    }

    /// <summary>One group per collider.</summary>
    [BurstCompile]
    struct FinishColliderImpulses : IJobParallelFor
    {
        [ReadOnly] public NativeArray<uint> LiveCount;
        [ReadOnly] public NativeArray<float4> ImpulseSums;
        [NativeDisableParallelForRestriction] public NativeArray<float4> ColliderImpulses;

        public unsafe void Execute(int group)
        {
            uint k = (uint)group, groups = ColliderForces.ParticleGroups(LiveCount[0]);
            float3* impulses = stackalloc float3[ColliderForces.Threads];
            float3* moments = stackalloc float3[ColliderForces.Threads];
            for (uint thread = 0; thread < ColliderForces.Threads; thread++)
            {
                float3 impulse = 0, moment = 0;
                for (uint g = thread; g < ColliderForces.MaxGroups; g += ColliderForces.Threads)
                {
                    if (g >= groups) break;
                    impulse += ImpulseSums[(int)(2 * (k * groups + g))].xyz;
                    moment += ImpulseSums[(int)(2 * (k * groups + g) + 1)].xyz;
                }
                impulses[thread] = impulse;
                moments[thread] = moment;
            }
            ColliderForces.SumOverGroup(impulses, moments);
            ColliderImpulses[(int)(2 * k)] += new float4(impulses[0], 0);
            ColliderImpulses[(int)(2 * k + 1)] += new float4(moments[0], 0);
        }
    }
}
