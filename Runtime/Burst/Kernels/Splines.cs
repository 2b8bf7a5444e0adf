using Rill.Sph.Core;
using Unity.Mathematics;
using static Unity.Mathematics.math;

namespace Rill.Sph.Kernels
{
    // Shaders/Common/CubicSpline.hlsl and SmoothingKernels.hlsl.
    static class Splines
    {
        public static float SplineKernel(in FluidConstants c, float r)
        {
            float q = r * c.InvSmoothingRadius;
            if (q <= 0.5f)
                return c.SplineScale * (6 * q * q * (q - 1) + 1);
            float t = max(1 - q, 0.0f);
            return 2 * c.SplineScale * t * t * t;
        }

        public static float3 SplineGradient(in FluidConstants c, float3 d, float r)
        {
            float q = r * c.InvSmoothingRadius;
            if (q <= 0.5f)
                return c.SplineGradientScale * c.InvSmoothingRadius * c.InvSmoothingRadius * (3 * q - 2) * d;
            float t = max(1 - q, 0.0f);
            return -c.SplineGradientScale * c.InvSmoothingRadius * t * t / r * d;
        }

        public static float Poly6(in FluidConstants c, float r2)
        {
            float q = max(c.SmoothingRadius2 - r2, 0.0f);
            return c.Poly6Scale * q * q * q;
        }

        public static float3 SpikyGradient(in FluidConstants c, float3 d, float r)
        {
            float q = max(c.SmoothingRadius - r, 0.0f);
            return c.SpikyGradientScale * q * q / max(r, c.MinDistance) * d;
        }

        public static float ViscosityLaplacian(in FluidConstants c, float r) => c.ViscosityLaplacianScale * max(c.SmoothingRadius - r, 0.0f);

        public static float Pressure(in FluidConstants c, float density) => c.Stiffness * (density - c.RestDensity);
    }
}
