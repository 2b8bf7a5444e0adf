using System.Collections.Generic;
using UnityEngine;

namespace Rill.Sph.Samples
{
    /// <summary>
    /// Builds the bowl of bowl.obj, a hemispherical shell with its rim up, as this object's mesh and Mesh Collider,
    /// and bakes its Fluid Mesh Field before the Fluid Simulator above it starts, so the sample needs no imported
    /// model and no baked asset. In a game, bake the field once in the editor instead: the Fluid Obstacle's button.
    /// </summary>
    [DefaultExecutionOrder(-100)]
    [RequireComponent(typeof(MeshFilter))]
    [RequireComponent(typeof(MeshCollider))]
    [RequireComponent(typeof(FluidObstacle))]
    public sealed class BowlMesh : MonoBehaviour
    {
        [Tooltip("Outer radius of the bowl in metres.")]
        [SerializeField, Min(0.01f)] float radius = 0.1f;

        [Tooltip("Thickness of its wall in metres; at least two nodes of the field.")]
        [SerializeField, Min(0.005f)] float wall = 0.025f;

        [Tooltip("Sectors around its axis.")]
        [SerializeField, Range(8, 64)] int sectors = 24;

        [Tooltip("Node spacing of the baked field in metres: half the particle spacing or less reads the wall best, at a slower start.")]
        [SerializeField, Min(0.002f)] float nodeSpacing = 0.01f;

        void Awake()
        {
            Mesh mesh = Build();
            GetComponent<MeshFilter>().sharedMesh = mesh;
            GetComponent<MeshCollider>().sharedMesh = mesh;
            var field = ScriptableObject.CreateInstance<FluidMeshField>();
            field.Bake(mesh, transform.lossyScale, nodeSpacing, 0.02f + 2 * nodeSpacing);
            GetComponent<FluidObstacle>().MeshField = field;
        }

        // The profile (outer quarter circle down to the axis, inner one back up to the rim) turned about y.
        Mesh Build()
        {
            const int arc = 8;
            var profile = new List<Vector3>();
            for (int k = 0; k <= arc; k++)
                profile.Add(Arc(radius, k, arc));
            for (int k = arc; k >= 0; k--)
                profile.Add(Arc(radius - wall, k, arc));

            var vertices = new List<Vector3>();
            var triangles = new List<int>();
            for (int k = 0; k < profile.Count; k++)
            {
                Vector3 a = profile[k], b = profile[(k + 1) % profile.Count];
                if (a.x == 0 && b.x == 0) continue;
                for (int j = 0; j < sectors; j++)
                {
                    int at = vertices.Count;
                    vertices.Add(Turn(a, j));
                    vertices.Add(Turn(a, j + 1));
                    vertices.Add(Turn(b, j + 1));
                    vertices.Add(Turn(b, j));
                    // Clockwise seen from outside, as Unity draws front faces.
                    triangles.AddRange(new[] { at, at + 2, at + 1, at, at + 3, at + 2 });
                }
            }
            var mesh = new Mesh { name = "Bowl" };
            mesh.SetVertices(vertices);
            mesh.SetTriangles(triangles, 0);
            mesh.RecalculateNormals();
            mesh.RecalculateBounds();
            return mesh;
        }

        static Vector3 Arc(float r, int k, int steps)
        {
            float angle = -0.5f * Mathf.PI * k / steps;
            return new Vector3(r * Mathf.Cos(angle), r * Mathf.Sin(angle), 0f);
        }

        Vector3 Turn(Vector3 p, int sector)
        {
            float phi = 2 * Mathf.PI * sector / sectors;
            return new Vector3(p.x * Mathf.Cos(phi), p.y, p.x * Mathf.Sin(phi));
        }
    }
}
