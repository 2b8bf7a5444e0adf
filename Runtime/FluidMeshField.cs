using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph
{
    /// <summary>
    /// A mesh's signed distance field, baked once in the editor (the Fluid Obstacle inspector's Bake button) so that
    /// a Mesh Collider can be a fluid obstacle without baking at run time. It holds the field of the mesh at one
    /// scale: bake again after scaling the object.
    /// </summary>
    public sealed class FluidMeshField : ScriptableObject
    {
        [SerializeField] Mesh source;
        [SerializeField] Vector3 bakedScale = Vector3.one;
        [SerializeField] float nodeSpacing;
        [SerializeField] int sizeX, sizeY, sizeZ;
        [SerializeField] Vector3 halfExtent;
        [Tooltip("The centre of the field's grid in the object's frame (scaled), relative to its pivot.")]
        [SerializeField] Vector3 centre;
        [Tooltip("The signed distances at the nodes (m), x fastest.")]
        [SerializeField] float[] values;

        SignedDistanceField field;

        public Mesh Source => source;
        public Vector3 BakedScale => bakedScale;
        public float NodeSpacing => nodeSpacing;
        public Vector3 Centre => centre;

        /// <summary>The field, or null if nothing was baked.</summary>
        public SignedDistanceField Field
        {
            get
            {
                if (field == null && values != null && values.Length == sizeX * sizeY * sizeZ && values.Length > 0)
                    field = new SignedDistanceField(sizeX, sizeY, sizeZ, new System.Numerics.Vector3(halfExtent.x, halfExtent.y, halfExtent.z), values);
                return field;
            }
        }

        /// <summary>
        /// Bakes mesh (read/write enabled, closed) at the object's scale: nodes nodeSpacing apart, reaching margin beyond
        /// it. Throws ArgumentException, naming what is wrong, for a mesh that cannot be read or has no triangles.
        /// </summary>
        public void Bake(Mesh mesh, Vector3 scale, float spacing, float margin)
        {
            if (mesh == null || !mesh.isReadable)
                throw new System.ArgumentException(mesh == null ? "no mesh to bake" : $"mesh '{mesh.name}' is not readable: turn on Read/Write in its import settings");
            Vector3[] meshVertices = mesh.vertices;
            var vertices = new System.Numerics.Vector3[meshVertices.Length];
            for (int i = 0; i < vertices.Length; i++)
            {
                Vector3 v = Vector3.Scale(meshVertices[i], scale);
                vertices[i] = new System.Numerics.Vector3(v.x, v.y, v.z);
            }
            SignedDistanceField baked = SignedDistanceField.FromMesh(vertices, mesh.triangles, margin, spacing, out System.Numerics.Vector3 c);
            source = mesh;
            bakedScale = scale;
            nodeSpacing = spacing;
            sizeX = baked.SizeX;
            sizeY = baked.SizeY;
            sizeZ = baked.SizeZ;
            halfExtent = new Vector3(baked.HalfExtent.X, baked.HalfExtent.Y, baked.HalfExtent.Z);
            centre = new Vector3(c.X, c.Y, c.Z);
            values = baked.Values;
            field = baked;
        }
    }
}
