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
    // Shaders/Time/Integrate.compute on the CPU.
    static class Integrate
    {
        public const int Threads = 128;
        public const float SprayDensity = 0.9f;
        const uint Clamped = 1u, InCollider = 2u;

        static bool Collide(in FluidConstants c, ref float x, ref float v, float lo, float hi)
        {
            if (x < lo)
            {
                x = lo;
                if (v < 0) v = -c.Restitution * v;
                return true;
            }
            if (x > hi)
            {
                x = hi;
                if (v > 0) v = -c.Restitution * v;
                return true;
            }
            return false;
        }

        public static uint Clamp(in FluidConstants c, NativeArray<float4> colliders, NativeArray<float> distances, ref float3 x, ref float3 v)
        {
            bool inCollider = false;
            if (c.ColliderCount > 0)
                inCollider = Colliders.Collide(c, colliders, distances, ref x, ref v);
            bool caught = Collide(c, ref x.x, ref v.x, c.BoxMin.X, c.BoxMax.X);
            caught = Collide(c, ref x.y, ref v.y, c.BoxMin.Y, c.BoxMax.Y) || caught;
            caught = Collide(c, ref x.z, ref v.z, c.BoxMin.Z, c.BoxMax.Z) || caught;
            return inCollider ? Clamped | InCollider : caught ? Clamped : 0u;
        }

        public static void CountCatch(in FluidConstants c, NativeArray<uint> penetrations, uint clamped, float density)
        {
            uint spray = density >= SprayDensity * c.RestDensity ? 0u : 1u;
            Hlsl.InterlockedAdd(penetrations, spray, 1u);
            if ((clamped & InCollider) != 0)
                Hlsl.InterlockedAdd(penetrations, 2 + spray, 1u);
        }

        public static float ContactWithFaces(in FluidConstants c, float x, float v, float lo, float hi, float dt)
        {
            v = max(v, min(-(x - lo - c.ContactMargin) / dt, 0.0f));
            return min(v, max((hi - x - c.ContactMargin) / dt, 0.0f));
        }
    }

    /// <summary>Integrate and IntegrateAdaptive: the kernels' Advance(i, dt).</summary>
    struct Advance
    {
        public static void Run(int i, float dt, in FluidConstants c, NativeArray<float4> sortedPositions, NativeArray<float4> sortedVelocities,
            NativeArray<uint> sortedIds, NativeArray<float> densities, NativeArray<float4> forces,
            NativeArray<float4> positions, NativeArray<float4> velocities, NativeArray<uint> ids, NativeArray<uint> penetrations,
            NativeArray<float4> colliders, NativeArray<float> distances)
        {
            float3 a = forces[i].xyz / densities[i] + Hlsl.xyz(c.Gravity);
            float3 v = sortedVelocities[i].xyz + a * dt;
            float3 x = sortedPositions[i].xyz + v * dt;
            uint clamped = Integrate.Clamp(c, colliders, distances, ref x, ref v);
            if (clamped != 0)
                Integrate.CountCatch(c, penetrations, clamped, densities[i]);
            positions[i] = new float4(x, sortedPositions[i].w);
            velocities[i] = new float4(v, sortedVelocities[i].w);
            ids[i] = sortedIds[i];
        }
    }

    /// <summary>Integrate (by TimeStep) and IntegrateAdaptive (by the clock's dt): the entry point fixes which (BurstKernels).</summary>
    [BurstCompile]
    struct IntegrateParticles : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<uint> LiveCount, SortedIds;
        [ReadOnly] public NativeArray<float4> SortedPositions, SortedVelocities, Forces, StepClock;
        [ReadOnly] public NativeArray<float> Densities, ColliderDistances;
        [ReadOnly] public NativeArray<float4> Colliders;
        public NativeArray<float4> Positions, Velocities;
        public NativeArray<uint> Ids;
        [NativeDisableParallelForRestriction] public NativeArray<uint> Penetrations;
        public uint Clocked;

        public IntegrateParticles By(bool clock) { Clocked = clock ? 1u : 0u; return this; }

        public void Execute(int i)
        {
            if (i >= LiveCount[0]) return;
            float dt = Clocked != 0 ? StepClock[0].x : FluidConstants.TimeStep;
            Advance.Run(i, dt, FluidConstants, SortedPositions, SortedVelocities, SortedIds, Densities, Forces, Positions, Velocities, Ids, Penetrations, Colliders, ColliderDistances);
        }
    }

    [BurstCompile]
    struct Advect : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<uint> LiveCount, SortedIds;
        [ReadOnly] public NativeArray<float4> SortedPositions, SortedVelocities, StepClock;
        [ReadOnly] public NativeArray<float> FluidDensities, ColliderDistances;
        [ReadOnly] public NativeArray<float4> Colliders;
        public NativeArray<float4> Positions, Velocities;
        public NativeArray<uint> Ids;
        [NativeDisableParallelForRestriction] public NativeArray<uint> Penetrations;

        public void Execute(int i)
        {
            ref FluidConstants c = ref FluidConstants;
            if (i >= LiveCount[0]) return;
            float dt = StepClock[0].x;
            float3 x = SortedPositions[i].xyz;
            float3 v = SortedVelocities[i].xyz;
            if (c.ColliderCount > 0)
                v += Kernels.Colliders.Contact(c, Colliders, ColliderDistances, x, v, dt, out _);
            v.x = Integrate.ContactWithFaces(c, x.x, v.x, c.BoxMin.X, c.BoxMax.X, dt);
            v.y = Integrate.ContactWithFaces(c, x.y, v.y, c.BoxMin.Y, c.BoxMax.Y, dt);
            v.z = Integrate.ContactWithFaces(c, x.z, v.z, c.BoxMin.Z, c.BoxMax.Z, dt);
            x += dt * v;
            uint clamped = Integrate.Clamp(c, Colliders, ColliderDistances, ref x, ref v);
            if (clamped != 0)
                Integrate.CountCatch(c, Penetrations, clamped, FluidDensities[i]);
            Positions[i] = new float4(x, SortedPositions[i].w);
            Velocities[i] = new float4(v, SortedVelocities[i].w);
            Ids[i] = SortedIds[i];
        }
    }

    /// <summary>MoveCollider: a rigid motion over dt, the centre along its velocity, q' = q + dt/2 (omega, 0) q normalised.</summary>
    struct MoveCollider
    {
        public const int Threads = 64, Record = 6;

        public static void Run(uint k, float dt, in FluidConstants c, NativeArray<float4> colliders)
        {
            if (k >= c.ColliderCount) return;
            int at = (int)(Record * k);
            float4 centerAndShape = colliders[at];
            float4 q = colliders[at + 1];
            float3 velocity = colliders[at + 3].xyz;
            float3 w = colliders[at + 4].xyz;
            float3 qv = q.xyz;
            float4 spin = new float4(q.w * w + cross(w, qv), -dot(w, qv));
            colliders[at] = new float4(centerAndShape.xyz + dt * velocity, (float)(uint)centerAndShape.w);
            colliders[at + 1] = normalize(q + 0.5f * dt * spin);
        }
    }

    [BurstCompile]
    struct MoveColliders : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [NativeDisableParallelForRestriction] public NativeArray<float4> Colliders;

        public void Execute(int k) => MoveCollider.Run((uint)k, FluidConstants.TimeStep, FluidConstants, Colliders);
    }

    [BurstCompile]
    struct MoveCollidersAdaptive : IJobParallelFor
    {
        public FluidConstants FluidConstants;
        [ReadOnly] public NativeArray<float4> StepClock;
        [NativeDisableParallelForRestriction] public NativeArray<float4> Colliders;

        public void Execute(int k) => MoveCollider.Run((uint)k, StepClock[0].x, FluidConstants, Colliders);
    }
}
