using System;
using System.Collections.Generic;
using System.Numerics;
using System.Threading.Tasks;

namespace Rill.Sph.Core
{
    /// <summary>
    /// A signed distance (m, negative inside) sampled on a grid of Size nodes spanning [-HalfExtent, HalfExtent] in
    /// the collider's frame, x fastest: the shape of a mesh collider. Read with trilinear interpolation and its
    /// exact gradient, as GridDistance of Shaders/Boundaries/Colliders.hlsl reads it. Bake it with a margin of at
    /// least the kernel radius around the shape: beyond the grid the distance is only estimated.
    /// </summary>
    public sealed class SignedDistanceField
    {
        public readonly int SizeX, SizeY, SizeZ;
        public readonly Vector3 HalfExtent;
        public readonly float[] Values;

        public const int MaxNodes = 1 << 22;

        public SignedDistanceField(int sizeX, int sizeY, int sizeZ, Vector3 halfExtent, float[] values)
        {
            if (sizeX < 2 || sizeY < 2 || sizeZ < 2 || (long)sizeX * sizeY * sizeZ > MaxNodes)
                throw new ArgumentOutOfRangeException(nameof(sizeX), $"({sizeX}, {sizeY}, {sizeZ}) nodes: at least 2 per axis and at most {MaxNodes} in all");
            if (!(halfExtent.X > 0 && halfExtent.Y > 0 && halfExtent.Z > 0))
                throw new ArgumentOutOfRangeException(nameof(halfExtent), halfExtent, "a half extent > 0 on every axis");
            if (values.Length != sizeX * sizeY * sizeZ)
                throw new ArgumentException($"{values.Length} values for {sizeX} x {sizeY} x {sizeZ} nodes", nameof(values));
            SizeX = sizeX;
            SizeY = sizeY;
            SizeZ = sizeZ;
            HalfExtent = halfExtent;
            Values = values;
        }

        public int NodeCount => Values.Length;

        /// <summary>A field sampled from a signed distance function of the point in the collider's frame, nodes at most `cell` apart.</summary>
        public static SignedDistanceField FromFunction(Func<Double3, double> distance, Vector3 halfExtent, float cell)
        {
            var (nx, ny, nz) = Nodes(halfExtent, cell);
            var values = new float[nx * ny * nz];
            Parallel.For(0, nz, z =>
            {
                for (int y = 0; y < ny; y++)
                for (int x = 0; x < nx; x++)
                    values[x + nx * (y + ny * z)] = (float)distance(Node(halfExtent, nx, ny, nz, x, y, z));
            });
            return new SignedDistanceField(nx, ny, nz, halfExtent, values);
        }

        /// <summary>
        /// A field baked from a closed triangle mesh (vertices in the collider's frame, three indices per triangle):
        /// the distance to the nearest triangle, negative where the generalized winding number is above one half in size
        /// (Jacobson, Kavan &amp; Sorkine-Hornung 2013, "Robust inside-outside segmentation using generalized winding
        /// numbers"), so that small holes do not turn the field inside out, and faces wound either way (OBJ files wind
        /// counter-clockwise, Unity clockwise) give the same field. The grid covers the mesh's bounds plus margin.
        /// </summary>
        public static SignedDistanceField FromMesh(IReadOnlyList<Vector3> vertices, IReadOnlyList<int> triangles, float margin, float cell, out Vector3 centre)
        {
            if (triangles.Count == 0 || triangles.Count % 3 != 0)
                throw new ArgumentException($"{triangles.Count} indices: a mesh needs three per triangle, at least one triangle", nameof(triangles));
            Vector3 lo = new Vector3(float.MaxValue), hi = new Vector3(float.MinValue);
            foreach (int i in triangles)
            {
                if (i < 0 || i >= vertices.Count)
                    throw new ArgumentOutOfRangeException(nameof(triangles), i, $"vertex indices in 0..{vertices.Count - 1}");
                lo = Vector3.Min(lo, vertices[i]);
                hi = Vector3.Max(hi, vertices[i]);
            }
            centre = 0.5f * (lo + hi);
            Vector3 c = centre;
            var local = new Double3[vertices.Count];
            for (int i = 0; i < vertices.Count; i++)
                local[i] = new Double3(vertices[i] - c);
            Vector3 halfExtent = 0.5f * (hi - lo) + new Vector3(margin);
            return FromFunction(p => MeshDistance(p, local, triangles), halfExtent, cell);
        }

        static double MeshDistance(Double3 p, Double3[] v, IReadOnlyList<int> t)
        {
            double nearest = double.MaxValue, solidAngle = 0;
            for (int k = 0; k < t.Count; k += 3)
            {
                Double3 a = v[t[k]], b = v[t[k + 1]], c = v[t[k + 2]];
                nearest = Math.Min(nearest, (ClosestPointOnTriangle(p, a, b, c) - p).Length);
                solidAngle += SolidAngle(a - p, b - p, c - p);
            }
            bool inside = Math.Abs(solidAngle) / (4 * Math.PI) > 0.5;
            return inside ? -nearest : nearest;
        }

        // The solid angle of a triangle seen from the origin (Van Oosterom & Strackee 1983, eq. 8), signed by its winding.
        static double SolidAngle(Double3 a, Double3 b, Double3 c)
        {
            double la = a.Length, lb = b.Length, lc = c.Length;
            double det = Double3.Dot(a, Double3.Cross(b, c));
            double div = la * lb * lc + Double3.Dot(a, b) * lc + Double3.Dot(b, c) * la + Double3.Dot(c, a) * lb;
            return 2 * Math.Atan2(det, div);
        }

        // The point of triangle abc nearest p, by the region of the triangle's plane p projects into
        // (the Voronoi regions of its vertices, edges and face).
        static Double3 ClosestPointOnTriangle(Double3 p, Double3 a, Double3 b, Double3 c)
        {
            Double3 ab = b - a, ac = c - a, ap = p - a;
            double d1 = Double3.Dot(ab, ap), d2 = Double3.Dot(ac, ap);
            if (d1 <= 0 && d2 <= 0) return a;
            Double3 bp = p - b;
            double d3 = Double3.Dot(ab, bp), d4 = Double3.Dot(ac, bp);
            if (d3 >= 0 && d4 <= d3) return b;
            double vc = d1 * d4 - d3 * d2;
            if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
            Double3 cp = p - c;
            double d5 = Double3.Dot(ab, cp), d6 = Double3.Dot(ac, cp);
            if (d6 >= 0 && d5 <= d6) return c;
            double vb = d5 * d2 - d1 * d6;
            if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
            double va = d3 * d6 - d5 * d4;
            if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
            double denominator = 1 / (va + vb + vc);
            return a + vb * denominator * ab + vc * denominator * ac;
        }

        static (int, int, int) Nodes(Vector3 halfExtent, float cell)
        {
            if (!(cell > 0))
                throw new ArgumentOutOfRangeException(nameof(cell), cell, "a node spacing > 0 m");
            int Axis(float half) => Math.Max(2, (int)Math.Ceiling(2 * half / cell) + 1);
            return (Axis(halfExtent.X), Axis(halfExtent.Y), Axis(halfExtent.Z));
        }

        static Double3 Node(Vector3 half, int nx, int ny, int nz, int x, int y, int z) => new Double3(
            -half.X + 2.0 * half.X * x / (nx - 1), -half.Y + 2.0 * half.Y * y / (ny - 1), -half.Z + 2.0 * half.Z * z / (nz - 1));

        /// <summary>
        /// phi at p (the collider's frame) and its gradient: trilinear inside the grid; beyond it, the distance to the
        /// grid's box added to the value at the nearest point of the box, the gradient pointing away from the box.
        /// </summary>
        public (double Distance, Double3 Gradient) Sample(Double3 p)
        {
            var half = new Double3(HalfExtent);
            var q = new Double3(Math.Clamp(p.X, -half.X, half.X), Math.Clamp(p.Y, -half.Y, half.Y), Math.Clamp(p.Z, -half.Z, half.Z));
            var cell = new Double3(2 * half.X / (SizeX - 1), 2 * half.Y / (SizeY - 1), 2 * half.Z / (SizeZ - 1));
            double gx = (q.X + half.X) / cell.X, gy = (q.Y + half.Y) / cell.Y, gz = (q.Z + half.Z) / cell.Z;
            int x0 = Math.Min((int)Math.Floor(gx), SizeX - 2), y0 = Math.Min((int)Math.Floor(gy), SizeY - 2), z0 = Math.Min((int)Math.Floor(gz), SizeZ - 2);
            double fx = gx - x0, fy = gy - y0, fz = gz - z0;
            double V(int dx, int dy, int dz) => Values[x0 + dx + SizeX * (y0 + dy + SizeY * (z0 + dz))];

            double c00 = V(0, 0, 0) + fx * (V(1, 0, 0) - V(0, 0, 0)), c10 = V(0, 1, 0) + fx * (V(1, 1, 0) - V(0, 1, 0));
            double c01 = V(0, 0, 1) + fx * (V(1, 0, 1) - V(0, 0, 1)), c11 = V(0, 1, 1) + fx * (V(1, 1, 1) - V(0, 1, 1));
            double c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
            double d = c0 + fz * (c1 - c0);

            double ddx = Lerp(Lerp(V(1, 0, 0) - V(0, 0, 0), V(1, 1, 0) - V(0, 1, 0), fy), Lerp(V(1, 0, 1) - V(0, 0, 1), V(1, 1, 1) - V(0, 1, 1), fy), fz) / cell.X;
            double ddy = Lerp(c10 - c00, c11 - c01, fz) / cell.Y;
            double ddz = (c1 - c0) / cell.Z;
            var gradient = new Double3(ddx, ddy, ddz);

            Double3 beyond = p - q;
            double reach = beyond.Length;
            if (reach > 0)
                return (d + reach, beyond / reach);
            double length = gradient.Length;
            return (d, length > 0 ? gradient / length : new Double3(0, 1, 0));
        }

        static double Lerp(double a, double b, double t) => a + t * (b - a);
    }
}
