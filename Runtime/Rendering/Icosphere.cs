using System.Collections.Generic;
using System.Numerics;

namespace Rill.Sph
{
    /// <summary>
    /// A unit-radius icosphere: an icosahedron with each face split into four, `subdivisions` times.
    /// Engine-free, so that Unity's mesh (SphereMesh) and the host's drawing path get the same triangles.
    /// Triangles wind clockwise seen from outside, Unity's front faces.
    /// </summary>
    public static class Icosphere
    {
        public static (Vector3[] vertices, int[] triangles) Create(int subdivisions)
        {
            float t = (1f + (float)System.Math.Sqrt(5.0)) / 2f;
            var vertices = new List<Vector3>
            {
                new Vector3(-1, t, 0), new Vector3(1, t, 0), new Vector3(-1, -t, 0), new Vector3(1, -t, 0),
                new Vector3(0, -1, t), new Vector3(0, 1, t), new Vector3(0, -1, -t), new Vector3(0, 1, -t),
                new Vector3(t, 0, -1), new Vector3(t, 0, 1), new Vector3(-t, 0, -1), new Vector3(-t, 0, 1),
            };
            var triangles = new List<int>
            {
                0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11,
                1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9,
                4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1,
            };
            for (int i = 0; i < vertices.Count; i++)
                vertices[i] = Vector3.Normalize(vertices[i]);

            for (int s = 0; s < subdivisions; s++)
            {
                var midpoints = new Dictionary<long, int>();
                var split = new List<int>(triangles.Count * 4);
                for (int f = 0; f < triangles.Count; f += 3)
                {
                    int a = triangles[f], b = triangles[f + 1], c = triangles[f + 2];
                    int ab = Midpoint(a, b, vertices, midpoints);
                    int bc = Midpoint(b, c, vertices, midpoints);
                    int ca = Midpoint(c, a, vertices, midpoints);
                    split.AddRange(new[] { a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca });
                }
                triangles = split;
            }
            return (vertices.ToArray(), triangles.ToArray());
        }

        static int Midpoint(int a, int b, List<Vector3> vertices, Dictionary<long, int> midpoints)
        {
            long key = a < b ? ((long)a << 32) | (uint)b : ((long)b << 32) | (uint)a;
            if (!midpoints.TryGetValue(key, out int index))
            {
                index = vertices.Count;
                vertices.Add(Vector3.Normalize((vertices[a] + vertices[b]) * 0.5f));
                midpoints.Add(key, index);
            }
            return index;
        }
    }
}
