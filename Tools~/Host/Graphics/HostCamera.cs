using System;
using System.Numerics;

namespace Rill.Sph.Host.Graphics
{
    /// <summary>
    /// A perspective camera with Unity's conventions: the view matrix looks down −z (Camera.worldToCameraMatrix),
    /// and the projection maps eye depth from the near to the far plane to 0..1 in D3D's clip space.
    /// Matrices act on column vectors, mul(M, v) in HLSL; Matrix4x4's Mij is row i, column j.
    /// </summary>
    public sealed class HostCamera
    {
        public Vector3 Position;
        public Vector3 Target;
        public Vector3 Up = Vector3.UnitY;
        /// <summary>Vertical field of view (degrees).</summary>
        public float FieldOfView = 40;
        public float Near = 0.05f, Far = 20f;

        public Matrix4x4 View
        {
            get
            {
                Vector3 forward = Vector3.Normalize(Target - Position);
                // Unity's world is left-handed: right = up × forward.
                Vector3 right = Vector3.Normalize(Vector3.Cross(Up, forward));
                Vector3 up = Vector3.Cross(forward, right);
                return new Matrix4x4(
                    right.X, right.Y, right.Z, -Vector3.Dot(right, Position),
                    up.X, up.Y, up.Z, -Vector3.Dot(up, Position),
                    -forward.X, -forward.Y, -forward.Z, Vector3.Dot(forward, Position),
                    0, 0, 0, 1);
            }
        }

        public Matrix4x4 Projection(int width, int height)
        {
            float f = 1 / MathF.Tan(FieldOfView * MathF.PI / 360), aspect = (float)width / height;
            float a = Far / (Near - Far), b = Near * Far / (Near - Far);
            return new Matrix4x4(
                f / aspect, 0, 0, 0,
                0, f, 0, 0,
                0, 0, a, b,
                0, 0, -1, 0);
        }

        public Matrix4x4 WorldToClip(int width, int height) => Matrix4x4.Multiply(Projection(width, height), View);

        /// <summary>The pixel (x right, y down, from the top-left corner) and depth a world point lands on.</summary>
        public (float x, float y, float depth) WorldToPixel(Vector3 p, int width, int height)
        {
            Vector4 clip = Apply(WorldToClip(width, height), new Vector4(p, 1));
            return ((clip.X / clip.W + 1) / 2 * width, (1 - clip.Y / clip.W) / 2 * height, clip.Z / clip.W);
        }

        /// <summary>The radius in pixels of a sphere's outline seen straight on: f·r / √(d² − r²) of half the height.</summary>
        public float ProjectedRadius(Vector3 centre, float radius, int height)
        {
            float d = Vector3.Distance(centre, Position);
            float f = 1 / MathF.Tan(FieldOfView * MathF.PI / 360);
            return f * radius / MathF.Sqrt(d * d - radius * radius) * height / 2;
        }

        public static Vector4 Apply(Matrix4x4 m, Vector4 v) => new Vector4(
            m.M11 * v.X + m.M12 * v.Y + m.M13 * v.Z + m.M14 * v.W,
            m.M21 * v.X + m.M22 * v.Y + m.M23 * v.Z + m.M24 * v.W,
            m.M31 * v.X + m.M32 * v.Y + m.M33 * v.Z + m.M34 * v.W,
            m.M41 * v.X + m.M42 * v.Y + m.M43 * v.Z + m.M44 * v.W);
    }
}
