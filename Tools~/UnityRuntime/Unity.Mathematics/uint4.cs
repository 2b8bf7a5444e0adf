// Unity.Mathematics 1.2, https://docs.unity3d.com/Packages/com.unity.mathematics@1.2/api/Unity.Mathematics.uint4.html
namespace Unity.Mathematics
{
    public struct uint4
    {
        public uint x, y, z, w;

        public uint4(uint x, uint y, uint z, uint w)
        {
            this.x = x;
            this.y = y;
            this.z = z;
            this.w = w;
        }

        public override string ToString() => $"uint4({x}, {y}, {z}, {w})";
    }
}
