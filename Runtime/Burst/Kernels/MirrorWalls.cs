using Rill.Sph.Core;
using Unity.Mathematics;
using static Unity.Mathematics.math;

namespace Rill.Sph.Kernels
{
    /// <summary>Shaders/Boundaries/MirrorWalls.hlsl: which faces mirror for a particle.</summary>
    struct Mirrors
    {
        public float3 twiceFace;
        public uint mask;

        static float NearerFace(in FluidConstants c, float x, float lo, float hi, uint bit, ref uint mask)
        {
            float face = x - lo <= hi - x ? min(lo, x) : max(hi, x);
            if (abs(x - face) < c.SmoothingRadius) mask |= bit;
            return 2 * face;
        }

        public static Mirrors At(in FluidConstants c, float3 x)
        {
            Mirrors m;
            m.mask = 0;
            m.twiceFace.x = NearerFace(c, x.x, c.BoxMin.X, c.BoxMax.X, 1u, ref m.mask);
            m.twiceFace.y = NearerFace(c, x.y, c.BoxMin.Y, c.BoxMax.Y, 2u, ref m.mask);
            m.twiceFace.z = NearerFace(c, x.z, c.BoxMin.Z, c.BoxMax.Z, 4u, ref m.mask);
            return m;
        }

        static float3 Reflected(uint subset) => float3(subset & 1u, (subset >> 1) & 1u, (subset >> 2) & 1u);

        public float3 Image(float3 x, uint subset) => x + Reflected(subset) * (twiceFace - 2 * x);

        public static float3 ImageVelocity(float3 v, uint subset) => v * (1 - 2 * Reflected(subset));

        /// <summary>NextSubset: the subsets of the near faces from mask down, each once.</summary>
        public uint Next(uint subset) => (subset - 1) & mask;
    }
}
