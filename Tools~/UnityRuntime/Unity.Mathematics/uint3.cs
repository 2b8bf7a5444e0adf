// Unity.Mathematics 1.2, https://docs.unity3d.com/Packages/com.unity.mathematics@1.2/api/Unity.Mathematics.uint3.html
namespace Unity.Mathematics
{
    public struct uint3
    {
        public uint x, y, z;

        public uint3(uint x, uint y, uint z)
        {
            this.x = x;
            this.y = y;
            this.z = z;
        }

        public override string ToString() => $"uint3({x}, {y}, {z})";
    }
}
