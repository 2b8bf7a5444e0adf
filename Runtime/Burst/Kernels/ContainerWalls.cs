using Rill.Sph.Core;
using Unity.Collections;
using Unity.Mathematics;
using static Unity.Mathematics.math;

namespace Rill.Sph.Kernels
{
    /// <summary>Shaders/Boundaries/ContainerWalls.hlsl's BoundarySample: the walls' volume, gradient and flux at a particle.</summary>
    struct BoundarySample
    {
        public float3 gradient;
        public float volume, flux;

        /// <summary>SampleColliders: the colliders alone (Dfsph takes the container as mirrors).</summary>
        public static BoundarySample OfColliders(in FluidConstants c, NativeArray<float4> colliders, NativeArray<float> distances, float3 x)
        {
            var b = BoundarySum.Empty();
            Colliders.Add(ref b, c, colliders, distances, x);
            return b.Finish();
        }

        /// <summary>SampleBoundaries: the container's walls as integrals and every collider (Wcsph).</summary>
        public static BoundarySample OfBoundaries(in FluidConstants c, NativeArray<float4> colliders, NativeArray<float> distances, float3 x)
        {
            var b = BoundarySum.Empty();
            b.AddContainer(c, x);
            Colliders.Add(ref b, c, colliders, distances, x);
            return b.Finish();
        }
    }

    /// <summary>ContainerWalls.hlsl's BoundarySum: the union of the walls' half-spaces and their contact layers.</summary>
    struct BoundarySum
    {
        public const float ContactVolume = 0.5f;

        float outside;
        float3 outsideGradient;
        float outsideFlux;
        float contact;
        float3 contactGradient;
        float contactFlux;

        public static BoundarySum Empty() => new BoundarySum { outside = 1 };

        static float WallVolume(float s)
        {
            if (s <= 0.5f)
                return 0.5f + s * (-1.4f + s * s * (8.0f / 3.0f + s * s * (-4.8f + 3.2f * s)));
            float t = 1 - s;
            return (8.0f / 15.0f) * t * t * t * t * t * (1 + 2 * s);
        }

        static float WallPlane(float s)
        {
            if (s <= 0.5f)
                return 1.4f + s * s * (-8 + s * s * (24 - 19.2f * s));
            float t = 1 - s;
            return 1.6f * t * t * t * t * (1 + 4 * s);
        }

        public void AddWall(in FluidConstants c, float distance, float3 inwardNormal, float3 wallVelocity)
        {
            distance = max(distance, 0.0f);
            float u = 1 - distance / c.WallContactReach;
            if (u > 0)
            {
                float3 gradient = -(3 * ContactVolume * u * u / c.WallContactReach) * inwardNormal;
                contact += ContactVolume * u * u * u;
                contactGradient += gradient;
                contactFlux += dot(wallVelocity, gradient);
            }

            float s = saturate((distance + c.WallOffset) * c.InvSmoothingRadius);
            if (s >= 1) return;
            float volume = WallVolume(s);
            float3 volumeGradient = -WallPlane(s) * c.InvSmoothingRadius * inwardNormal;
            outsideGradient = outsideGradient * (1 - volume) - outside * volumeGradient;
            outsideFlux = outsideFlux * (1 - volume) - outside * dot(wallVelocity, volumeGradient);
            outside *= 1 - volume;
        }

        public void AddContainer(in FluidConstants c, float3 x)
        {
            AddWall(c, x.x - c.BoxMin.X, float3(1, 0, 0), 0);
            AddWall(c, c.BoxMax.X - x.x, float3(-1, 0, 0), 0);
            AddWall(c, x.y - c.BoxMin.Y, float3(0, 1, 0), 0);
            AddWall(c, c.BoxMax.Y - x.y, float3(0, -1, 0), 0);
            AddWall(c, x.z - c.BoxMin.Z, float3(0, 0, 1), 0);
            AddWall(c, c.BoxMax.Z - x.z, float3(0, 0, -1), 0);
        }

        public float Outside => outside;
        public float3 OutsideGradient => outsideGradient;
        public float3 ContactGradient => contactGradient;

        public BoundarySample Finish() => new BoundarySample
        {
            volume = 1 - outside + contact,
            gradient = contactGradient - outsideGradient,
            flux = contactFlux - outsideFlux,
        };
    }
}
