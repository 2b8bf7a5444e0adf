using Rill.Sph.Core;
using Unity.Collections;
using Unity.Mathematics;
using static Unity.Mathematics.math;

namespace Rill.Sph.Kernels
{
    /// <summary>Shaders/Boundaries/Colliders.hlsl's Collider: one record of COLLIDER_RECORD float4s (ColliderRecord).</summary>
    struct Collider
    {
        public const int Record = 6, MaxColliders = 64;
        const uint Box = 1, Capsule = 2, Mesh = 3;

        public float3 center;
        public uint shape;
        public float4 rotation;
        public float3 extents, velocity, angularVelocity;
        public uint3 gridSize;
        public uint gridStart;

        public static Collider Load(NativeArray<float4> colliders, uint k)
        {
            int at = (int)(Record * k);
            float4 centerAndShape = colliders[at];
            float4 grid = colliders[at + 5];
            return new Collider
            {
                center = centerAndShape.xyz,
                shape = (uint)centerAndShape.w,
                rotation = colliders[at + 1],
                extents = colliders[at + 2].xyz,
                velocity = colliders[at + 3].xyz,
                angularVelocity = colliders[at + 4].xyz,
                gridSize = new uint3((uint)grid.x, (uint)grid.y, (uint)grid.z),
                gridStart = (uint)grid.w,
            };
        }

        float GridValue(NativeArray<float> distances, uint x, uint y, uint z)
            => distances[(int)(gridStart + x + gridSize.x * (y + gridSize.y * z))];

        // A mesh's phi and grad phi: trilinear in the grid's cell, the exact gradient of the trilinear field; beyond
        // the grid the distance to its box is added (SignedDistanceField.Sample).
        float GridDistance(NativeArray<float> distances, float3 p, out float3 gradient)
        {
            float3 q = clamp(p, -extents, extents);
            float3 cell = 2 * extents / float3(gridSize.x - 1, gridSize.y - 1, gridSize.z - 1);
            float3 g = (q + extents) / cell;
            uint ix = min((uint)floor(g.x), gridSize.x - 2), iy = min((uint)floor(g.y), gridSize.y - 2), iz = min((uint)floor(g.z), gridSize.z - 2);
            float3 f = g - float3(ix, iy, iz);

            float v000 = GridValue(distances, ix, iy, iz), v100 = GridValue(distances, ix + 1, iy, iz);
            float v010 = GridValue(distances, ix, iy + 1, iz), v110 = GridValue(distances, ix + 1, iy + 1, iz);
            float v001 = GridValue(distances, ix, iy, iz + 1), v101 = GridValue(distances, ix + 1, iy, iz + 1);
            float v011 = GridValue(distances, ix, iy + 1, iz + 1), v111 = GridValue(distances, ix + 1, iy + 1, iz + 1);
            float c00 = lerp(v000, v100, f.x), c10 = lerp(v010, v110, f.x);
            float c01 = lerp(v001, v101, f.x), c11 = lerp(v011, v111, f.x);
            float c0 = lerp(c00, c10, f.y), c1 = lerp(c01, c11, f.y);
            float d = lerp(c0, c1, f.z);

            float3 slope = float3(
                lerp(lerp(v100 - v000, v110 - v010, f.y), lerp(v101 - v001, v111 - v011, f.y), f.z),
                lerp(c10 - c00, c11 - c01, f.z),
                c1 - c0) / cell;

            float3 beyond = p - q;
            float reach = length(beyond);
            if (reach > 0)
            {
                gradient = beyond / reach;
                return d + reach;
            }
            float length2 = dot(slope, slope);
            gradient = length2 > 0 ? slope * rsqrt(length2) : float3(0, 1, 0);
            return d;
        }

        static float3 Rotate(float4 q, float3 v)
        {
            float3 t = 2 * cross(q.xyz, v);
            return v + q.w * t + cross(q.xyz, t);
        }

        static float3 InverseRotate(float4 q, float3 v) => Rotate(new float4(-q.xyz, q.w), v);

        static float SignOf(float x) => x < 0 ? -1.0f : 1.0f;

        /// <summary>phi(x), negative inside, and grad phi, the unit normal out of the collider.</summary>
        public float SignedDistance(NativeArray<float> distances, float3 x, out float3 normal)
        {
            float3 p = InverseRotate(rotation, x - center);
            float3 n;
            float d;
            if (shape == Mesh)
            {
                d = GridDistance(distances, p, out n);
            }
            else if (shape == Box)
            {
                float3 q = abs(p) - extents;
                float3 beyond = max(q, 0.0f);
                float reach = length(beyond);
                if (reach > 0)
                {
                    d = reach;
                    n = float3(SignOf(p.x), SignOf(p.y), SignOf(p.z)) * beyond / reach;
                }
                else
                {
                    d = max(q.x, max(q.y, q.z));
                    if (q.x == d)
                        n = float3(SignOf(p.x), 0, 0);
                    else if (q.y == d)
                        n = float3(0, SignOf(p.y), 0);
                    else
                        n = float3(0, 0, SignOf(p.z));
                }
            }
            else
            {
                float3 a = p;
                if (shape == Capsule)
                    a.y -= clamp(p.y, -extents.y, extents.y);
                float r = length(a);
                n = r > 0 ? a / r : float3(0, 1, 0);
                d = r - extents.x;
            }
            normal = Rotate(rotation, n);
            return d;
        }

        public float3 SurfaceVelocity(float3 y) => velocity + cross(angularVelocity, y - center);
    }

    /// <summary>The loops of Colliders.hlsl over every collider.</summary>
    static class Colliders
    {
        public static void Add(ref BoundarySum b, in FluidConstants c, NativeArray<float4> colliders, NativeArray<float> distances, float3 x)
        {
            if (c.ColliderCount > 0)
            {
                for (uint k = 0; k < Collider.MaxColliders; k++)
                {
                    if (k >= c.ColliderCount) break;
                    Collider collider = Collider.Load(colliders, k);
                    float d = collider.SignedDistance(distances, x, out float3 normal);
                    if (d < c.SmoothingRadius)
                        b.AddWall(c, d, normal, collider.SurfaceVelocity(x - max(d, 0.0f) * normal));
                }
            }
        }

        /// <summary>GradientShare: collider focus's part of SampleColliders' gradient, and its surface point nearest x.</summary>
        public static float3 GradientShare(in FluidConstants c, NativeArray<float4> colliders, NativeArray<float> distances, float3 x, uint focus, out float3 surface)
        {
            BoundarySum others = BoundarySum.Empty(), own = BoundarySum.Empty();
            surface = x;
            for (uint k = 0; k < Collider.MaxColliders; k++)
            {
                if (k >= c.ColliderCount) break;
                Collider collider = Collider.Load(colliders, k);
                float d = collider.SignedDistance(distances, x, out float3 normal);
                if (k == focus)
                    surface = x - max(d, 0.0f) * normal;
                if (d < c.SmoothingRadius)
                {
                    if (k == focus)
                        own.AddWall(c, d, normal, 0);
                    else
                        others.AddWall(c, d, normal, 0);
                }
            }
            return own.ContactGradient - others.Outside * own.OutsideGradient;
        }

        /// <summary>ContactWithColliders: the velocity-level contact (restitution 0), and the collider (k + 1) that changed it last.</summary>
        public static float3 Contact(in FluidConstants c, NativeArray<float4> colliders, NativeArray<float> distances, float3 x, float3 v, float dt, out uint touched)
        {
            float3 dv = 0;
            touched = 0;
            for (uint k = 0; k < Collider.MaxColliders; k++)
            {
                if (k >= c.ColliderCount) break;
                Collider collider = Collider.Load(colliders, k);
                float d = collider.SignedDistance(distances, x, out float3 normal);
                if (d < c.SmoothingRadius)
                {
                    float vn = dot(v + dv - collider.SurfaceVelocity(x - max(d, 0.0f) * normal), normal);
                    float least = min(-(d - c.ContactMargin) / dt, 0.0f);
                    if (vn < least)
                    {
                        dv += (least - vn) * normal;
                        touched = k + 1;
                    }
                }
            }
            return dv;
        }

        /// <summary>CollideWithColliders: the safety net, a particle inside put back on the surface.</summary>
        public static bool Collide(in FluidConstants c, NativeArray<float4> colliders, NativeArray<float> distances, ref float3 x, ref float3 v)
        {
            bool caught = false;
            for (uint k = 0; k < Collider.MaxColliders; k++)
            {
                if (k >= c.ColliderCount) break;
                Collider collider = Collider.Load(colliders, k);
                float d = collider.SignedDistance(distances, x, out float3 normal);
                if (d < 0)
                {
                    x -= d * normal;
                    float vn = dot(v - collider.SurfaceVelocity(x), normal);
                    if (vn < 0) v -= (1 + c.Restitution) * vn * normal;
                    caught = true;
                }
            }
            return caught;
        }
    }
}
