// Unity.Mathematics 1.2, https://docs.unity3d.com/Packages/com.unity.mathematics@1.2/api/Unity.Mathematics.uint2.html
namespace Unity.Mathematics
{
    public struct uint2
    {
        public uint x, y;

        public uint2(uint x, uint y)
        {
            this.x = x;
            this.y = y;
        }

        public override string ToString() => $"uint2({x}, {y})";
    }
}
