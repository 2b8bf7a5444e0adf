using System.Collections.Generic;
using UnityEngine;

namespace Rill.Sph
{
    /// <summary>The Icosphere as a Unity mesh.</summary>
    public static class SphereMesh
    {
        public static Mesh Create(int subdivisions)
        {
            var (points, triangles) = Icosphere.Create(subdivisions);
            var vertices = new List<Vector3>(points.Length);
            foreach (System.Numerics.Vector3 p in points)
                vertices.Add(new Vector3(p.X, p.Y, p.Z));

            var mesh = new Mesh { name = $"Rill Icosphere {subdivisions}" };
            mesh.SetVertices(vertices);
            // On a unit sphere the normal is the position.
            mesh.SetNormals(vertices);
            mesh.SetTriangles(new List<int>(triangles), 0);
            mesh.RecalculateBounds();
            return mesh;
        }
    }
}
