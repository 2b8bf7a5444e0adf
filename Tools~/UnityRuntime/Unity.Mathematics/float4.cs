// Unity.Mathematics 1.2, https://docs.unity3d.com/Packages/com.unity.mathematics@1.2/api/Unity.Mathematics.float4.html
namespace Unity.Mathematics
{
    public struct float4
    {
        public float x, y, z, w;

        public float4(float x, float y, float z, float w)
        {
            this.x = x;
            this.y = y;
            this.z = z;
            this.w = w;
        }

        public float4(float3 xyz, float w)
        {
            x = xyz.x;
            y = xyz.y;
            z = xyz.z;
            this.w = w;
        }

        public static implicit operator float4(float v) => new float4(v, v, v, v);

        /// <summary>The swizzle: a copy of the first three components.</summary>
        public float3 xyz => new float3(x, y, z);

        public override string ToString() => $"float4({x}f, {y}f, {z}f, {w}f)";
    }
}
