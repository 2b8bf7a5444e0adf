// Unity.Mathematics 1.2, https://docs.unity3d.com/Packages/com.unity.mathematics@1.2/api/Unity.Mathematics.int3.html
namespace Unity.Mathematics
{
    public struct int3
    {
        public int x, y, z;

        public int3(int x, int y, int z)
        {
            this.x = x;
            this.y = y;
            this.z = z;
        }

        // C#'s float-to-int conversion per component: truncation toward zero, as in Unity.Mathematics.
        public static explicit operator int3(float3 v) => new int3((int)v.x, (int)v.y, (int)v.z);

        public static int3 operator -(int3 lhs, int rhs) => new int3(lhs.x - rhs, lhs.y - rhs, lhs.z - rhs);

        public override string ToString() => $"int3({x}, {y}, {z})";
    }
}
