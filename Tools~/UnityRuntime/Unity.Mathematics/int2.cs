// Unity.Mathematics 1.2, https://docs.unity3d.com/Packages/com.unity.mathematics@1.2/api/Unity.Mathematics.int2.html
namespace Unity.Mathematics
{
    public struct int2
    {
        public int x, y;

        public int2(int x, int y)
        {
            this.x = x;
            this.y = y;
        }

        public override string ToString() => $"int2({x}, {y})";
    }
}
