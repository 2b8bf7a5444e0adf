// Unity.Mathematics 1.2, https://docs.unity3d.com/Packages/com.unity.mathematics@1.2/api/Unity.Mathematics.math.html
// The functions the CPU device's kernels call, with Unity.Mathematics' semantics where they differ from
// System.Math: min and max return x when y is NaN, and clamp is max(lower, min(upper, x)), so an
// upper bound below the lower one gives the lower bound.
namespace Unity.Mathematics
{
    public static class math
    {
        public static float3 float3(float x, float y, float z) => new float3(x, y, z);
        public static float4 float4(float3 xyz, float w) => new float4(xyz.x, xyz.y, xyz.z, w);
        public static int2 int2(int x, int y) => new int2(x, y);
        public static int3 int3(int x, int y, int z) => new int3(x, y, z);

        public static uint4 uint4(uint x, uint y, uint z, uint w) => new uint4(x, y, z, w);

        public static float asfloat(uint x) => System.BitConverter.Int32BitsToSingle(unchecked((int)x));
        public static uint asuint(float x) => unchecked((uint)System.BitConverter.SingleToInt32Bits(x));

        public static uint min(uint x, uint y) => x < y ? x : y;
        public static uint max(uint x, uint y) => x > y ? x : y;
        public static int min(int x, int y) => x < y ? x : y;
        public static int max(int x, int y) => x > y ? x : y;
        public static float3 min(float3 x, float3 y) => new float3(min(x.x, y.x), min(x.y, y.y), min(x.z, y.z));
        public static float3 max(float3 x, float3 y) => new float3(max(x.x, y.x), max(x.y, y.y), max(x.z, y.z));
        public static float abs(float x) => System.Math.Abs(x);
        public static float saturate(float x) => clamp(x, 0.0f, 1.0f);
        public static float clamp(float valueToClamp, float lowerBound, float upperBound) => max(lowerBound, min(upperBound, valueToClamp));
        public static float length(float3 x) => sqrt(dot(x, x));
        public static float lerp(float x, float y, float s) => x + s * (y - x);
        public static float3 abs(float3 x) => new float3(abs(x.x), abs(x.y), abs(x.z));
        public static float3 clamp(float3 valueToClamp, float3 lowerBound, float3 upperBound) => max(lowerBound, min(upperBound, valueToClamp));
        public static float dot(float4 x, float4 y) => x.x * y.x + x.y * y.y + x.z * y.z + x.w * y.w;
        public static float3 cross(float3 x, float3 y) => new float3(x.y * y.z - x.z * y.y, x.z * y.x - x.x * y.z, x.x * y.y - x.y * y.x);
        public static float rsqrt(float x) => 1.0f / sqrt(x);
        public static float3 normalize(float3 x) => rsqrt(dot(x, x)) * x;
        public static float4 normalize(float4 x) => rsqrt(dot(x, x)) * x;

        /// <summary>Trailing zero bits; 32 for 0 (HLSL's firstbitlow gives 0xFFFFFFFF there).</summary>
        public static int tzcnt(uint x)
        {
            if (x == 0) return 32;
            int n = 0;
            while ((x & 1) == 0) { x >>= 1; n++; }
            return n;
        }

        public static float min(float x, float y) => float.IsNaN(y) || x < y ? x : y;
        public static float max(float x, float y) => float.IsNaN(y) || x > y ? x : y;

        public static int clamp(int valueToClamp, int lowerBound, int upperBound)
            => System.Math.Max(lowerBound, System.Math.Min(upperBound, valueToClamp));

        public static int3 clamp(int3 valueToClamp, int3 lowerBound, int3 upperBound) => new int3(
            clamp(valueToClamp.x, lowerBound.x, upperBound.x),
            clamp(valueToClamp.y, lowerBound.y, upperBound.y),
            clamp(valueToClamp.z, lowerBound.z, upperBound.z));

        public static float dot(float3 x, float3 y) => x.x * y.x + x.y * y.y + x.z * y.z;

        // In single precision: the double result rounded once, as Unity.Mathematics computes it.
        public static float sqrt(float x) => (float)System.Math.Sqrt(x);

        public static float floor(float x) => (float)System.Math.Floor(x);
        public static float pow(float x, float y) => (float)System.Math.Pow(x, y);
        public static float3 floor(float3 x) => new float3(floor(x.x), floor(x.y), floor(x.z));
    }
}
