using System.Numerics;

namespace Rill.Sph.Core
{
    /// <summary>
    /// One collider as the float4s of the Colliders buffer (LoadCollider of Shaders/Boundaries/Colliders.hlsl):
    /// (centre, shape), rotation, (extents, 1 if it reports its force), (velocity, 0), (angular velocity, 0),
    /// (a mesh's grid nodes per axis, where its values start in ColliderDistances).
    /// </summary>
    public struct ColliderRecord
    {
        public Vector4 CenterAndShape;
        public Vector4 Rotation;
        public Vector4 Extents;
        public Vector4 Velocity;
        public Vector4 AngularVelocity;
        public Vector4 Grid;

        /// <summary>float4s per collider (COLLIDER_RECORD).</summary>
        public const int Float4s = 6;

        /// <summary>fieldOffset: where a mesh collider's field starts in the ColliderDistances buffer.</summary>
        public static ColliderRecord From(FluidCollider c, int fieldOffset = 0)
        {
            SignedDistanceField f = c.Field;
            Quaternion q = Quaternion.Normalize(c.Rotation);
            return new ColliderRecord
            {
                CenterAndShape = new Vector4(c.Center, (float)c.Shape),
                Rotation = new Vector4(q.X, q.Y, q.Z, q.W),
                Extents = new Vector4(c.Extents, c.ReportsForce ? 1 : 0),
                Velocity = new Vector4(c.Velocity, 0),
                AngularVelocity = new Vector4(c.AngularVelocity, 0),
                Grid = c.Shape == ColliderShape.Mesh ? new Vector4(f.SizeX, f.SizeY, f.SizeZ, fieldOffset) : Vector4.Zero,
            };
        }

        /// <summary>Puts the record at collider index k of a Colliders buffer's float4s.</summary>
        public void Write(Vector4[] buffer, int k)
        {
            int at = Float4s * k;
            buffer[at] = CenterAndShape;
            buffer[at + 1] = Rotation;
            buffer[at + 2] = Extents;
            buffer[at + 3] = Velocity;
            buffer[at + 4] = AngularVelocity;
            buffer[at + 5] = Grid;
        }

        public static ColliderRecord Read(Vector4[] buffer, int k)
        {
            int at = Float4s * k;
            return new ColliderRecord
            {
                CenterAndShape = buffer[at], Rotation = buffer[at + 1], Extents = buffer[at + 2],
                Velocity = buffer[at + 3], AngularVelocity = buffer[at + 4], Grid = buffer[at + 5],
            };
        }

        public FluidCollider ToCollider() => new FluidCollider
        {
            Shape = (ColliderShape)(int)CenterAndShape.W,
            Center = new Vector3(CenterAndShape.X, CenterAndShape.Y, CenterAndShape.Z),
            Rotation = new Quaternion(Rotation.X, Rotation.Y, Rotation.Z, Rotation.W),
            Extents = new Vector3(Extents.X, Extents.Y, Extents.Z),
            Velocity = new Vector3(Velocity.X, Velocity.Y, Velocity.Z),
            AngularVelocity = new Vector3(AngularVelocity.X, AngularVelocity.Y, AngularVelocity.Z),
            ReportsForce = Extents.W != 0,
        };
    }
}
