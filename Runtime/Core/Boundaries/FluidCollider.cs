using System;
using System.Collections.Generic;
using System.Numerics;

namespace Rill.Sph.Core
{
    public enum ColliderShape
    {
        Sphere = 0,
        Box = 1,
        Capsule = 2,
        /// <summary>A signed distance field (SignedDistanceField), e.g. baked from a mesh.</summary>
        Mesh = 3,
    }

    /// <summary>
    /// A solid shape in the fluid, a boundary of the same model as the container's walls
    /// (Shaders/Boundaries/Colliders.hlsl, Documentation~/colliders.md), in world units: a scaled Unity
    /// collider is given here with its scale applied. A collider with a velocity moves rigidly; the solver
    /// carries it along substep by substep and the fluid feels its motion through the boundary.
    /// </summary>
    [Serializable]
    public struct FluidCollider
    {
        public ColliderShape Shape;
        public Vector3 Center;
        /// <summary>From the collider's frame to the world.</summary>
        public Quaternion Rotation;
        /// <summary>Box: the half sizes. Sphere: X is the radius. Capsule: X is the radius, Y half the length of its axis (local y) between the centres of its caps. Mesh: the field's HalfExtent.</summary>
        public Vector3 Extents;
        /// <summary>Mesh: its signed distance field, in the collider's frame.</summary>
        public SignedDistanceField Field;
        /// <summary>Of the centre (m/s).</summary>
        public Vector3 Velocity;
        /// <summary>About the centre, world axes (rad/s).</summary>
        public Vector3 AngularVelocity;
        /// <summary>Sum the fluid's impulse on it each substep (FluidSolver.ReadColliderImpulses), as a two-way rigid body needs; Dfsph only.</summary>
        public bool ReportsForce;

        public const int MaxColliders = 64;

        public static FluidCollider Sphere(Vector3 center, float radius) => new FluidCollider
        {
            Shape = ColliderShape.Sphere, Center = center, Rotation = Quaternion.Identity, Extents = new Vector3(radius, 0, 0),
        };

        public static FluidCollider Box(Vector3 center, Vector3 halfSize, Quaternion rotation) => new FluidCollider
        {
            Shape = ColliderShape.Box, Center = center, Rotation = rotation, Extents = halfSize,
        };

        public static FluidCollider Box(Vector3 center, Vector3 halfSize) => Box(center, halfSize, Quaternion.Identity);

        public static FluidCollider Capsule(Vector3 center, float radius, float halfLength, Quaternion rotation) => new FluidCollider
        {
            Shape = ColliderShape.Capsule, Center = center, Rotation = rotation, Extents = new Vector3(radius, halfLength, 0),
        };

        /// <summary>A collider of any closed shape: its signed distance field, centred on center and turned by rotation.</summary>
        public static FluidCollider Mesh(Vector3 center, Quaternion rotation, SignedDistanceField field) => new FluidCollider
        {
            Shape = ColliderShape.Mesh, Center = center, Rotation = rotation, Extents = field?.HalfExtent ?? Vector3.Zero, Field = field,
        };

        /// <summary>This collider, with the fluid's impulse on it summed (ReportsForce).</summary>
        public FluidCollider Reporting()
        {
            FluidCollider c = this;
            c.ReportsForce = true;
            return c;
        }

        /// <summary>This collider moving rigidly.</summary>
        public FluidCollider Moving(Vector3 velocity, Vector3 angularVelocity = default)
        {
            FluidCollider c = this;
            c.Velocity = velocity;
            c.AngularVelocity = angularVelocity;
            return c;
        }

        public bool Moves => Velocity != Vector3.Zero || AngularVelocity != Vector3.Zero;

        /// <summary>phi(x), negative inside, and grad phi, the unit normal out of the collider: SignedDistance of Colliders.hlsl in double.</summary>
        public (double Distance, Double3 Normal) SignedDistance(Double3 x)
        {
            Double3 p = InverseRotate(x - new Double3(Center));
            Double3 n;
            double d;
            if (Shape == ColliderShape.Mesh)
            {
                (d, n) = Field.Sample(p);
            }
            else if (Shape == ColliderShape.Box)
            {
                Double3 q = new Double3(Math.Abs(p.X) - Extents.X, Math.Abs(p.Y) - Extents.Y, Math.Abs(p.Z) - Extents.Z);
                var beyond = new Double3(Math.Max(q.X, 0), Math.Max(q.Y, 0), Math.Max(q.Z, 0));
                double reach = beyond.Length;
                if (reach > 0)
                {
                    d = reach;
                    n = new Double3(SignOf(p.X) * beyond.X, SignOf(p.Y) * beyond.Y, SignOf(p.Z) * beyond.Z) / reach;
                }
                else
                {
                    d = Math.Max(q.X, Math.Max(q.Y, q.Z));
                    n = q.X == d ? new Double3(SignOf(p.X), 0, 0) : q.Y == d ? new Double3(0, SignOf(p.Y), 0) : new Double3(0, 0, SignOf(p.Z));
                }
            }
            else
            {
                Double3 a = p;
                if (Shape == ColliderShape.Capsule)
                    a = new Double3(p.X, p.Y - Math.Clamp(p.Y, -Extents.Y, Extents.Y), p.Z);
                double r = a.Length;
                n = r > 0 ? a / r : new Double3(0, 1, 0);
                d = r - Extents.X;
            }
            return (d, Rotate(n));
        }

        /// <summary>The velocity of the collider's material at the point y.</summary>
        public Double3 SurfaceVelocity(Double3 y) => new Double3(Velocity) + Double3.Cross(new Double3(AngularVelocity), y - new Double3(Center));

        /// <summary>
        /// The collider after dt of its rigid motion, as MoveCollider of Integrate.compute: the centre along its
        /// velocity, the rotation by q' = q + dt/2 (omega, 0) q, normalised.
        /// </summary>
        public FluidCollider Advanced(double dt)
        {
            FluidCollider c = this;
            Quaternion q = Quaternion.Normalize(Rotation);
            Vector3 w = AngularVelocity, v = new Vector3(q.X, q.Y, q.Z);
            Vector3 spinVector = q.W * w + Vector3.Cross(w, v);
            var spin = new Quaternion(spinVector, -Vector3.Dot(w, v));
            c.Center = Center + (float)dt * Velocity;
            c.Rotation = Quaternion.Normalize(new Quaternion(
                (float)(q.X + 0.5 * dt * spin.X), (float)(q.Y + 0.5 * dt * spin.Y), (float)(q.Z + 0.5 * dt * spin.Z), (float)(q.W + 0.5 * dt * spin.W)));
            return c;
        }

        /// <summary>The impulses are the reaction to Dfsph's solves; the other methods have none to sum yet.</summary>
        public static SettingsProblem ReportsForceProblem(string name, PressureMethod method)
            => new SettingsProblem(name + ".ReportsForce", $"true with Method {method}", "false, or Method Dfsph: only its solves sum the fluid's impulse on a collider");

        /// <summary>True if Validate would find nothing; allocates nothing.</summary>
        public bool IsValid => Validate(null, null);

        /// <summary>Adds the problems of this collider, named as it is in the scene (e.g. Colliders[2]), to problems (none when null); true if it has none.</summary>
        public bool Validate(string name, List<SettingsProblem> problems)
        {
            bool valid = true;
            void Refuse(string parameter, string value, string allowed)
            {
                valid = false;
                problems?.Add(new SettingsProblem(name + parameter, value, allowed));
            }

            if ((uint)Shape > (uint)ColliderShape.Mesh)
                Refuse(".Shape", Shape.ToString(), "Sphere, Box, Capsule or Mesh");
            if (Shape == ColliderShape.Mesh && Field == null)
                Refuse(".Field", "null", "the mesh's signed distance field (SignedDistanceField)");
            if (!IsFinite(Center) || !IsFinite(Velocity) || !IsFinite(AngularVelocity) || !IsFinite(Extents))
                Refuse("", Center.ToString(), "a finite centre, extents, velocity and angular velocity");
            float rotationLength = Rotation.Length();
            if (!FluidSettings.IsFinite(rotationLength) || Math.Abs(rotationLength - 1) > 1e-3f)
                Refuse(".Rotation", Rotation.ToString(), "a unit quaternion (length 1 within 1e-3)");
            if (Shape == ColliderShape.Box && !(Extents.X > 0 && Extents.Y > 0 && Extents.Z > 0))
                Refuse(".HalfSize", Extents.ToString(), "half sizes > 0 m on every axis");
            if ((Shape == ColliderShape.Sphere || Shape == ColliderShape.Capsule) && !(Extents.X > 0))
                Refuse(".Radius", Extents.X.ToString("R", System.Globalization.CultureInfo.InvariantCulture), "a radius > 0 m");
            if (Shape == ColliderShape.Capsule && !(Extents.Y >= 0))
                Refuse(".HalfLength", Extents.Y.ToString("R", System.Globalization.CultureInfo.InvariantCulture), "a half length >= 0 m");
            return valid;
        }

        Double3 Rotate(Double3 v) => Rotate(Quaternion.Normalize(Rotation), v);

        Double3 InverseRotate(Double3 v) => Rotate(Quaternion.Conjugate(Quaternion.Normalize(Rotation)), v);

        // v + w t + u x t with t = 2 u x v, u the vector part of q: Rotate of Colliders.hlsl.
        static Double3 Rotate(Quaternion q, Double3 v)
        {
            var u = new Double3(q.X, q.Y, q.Z);
            Double3 t = 2 * Double3.Cross(u, v);
            return v + q.W * t + Double3.Cross(u, t);
        }

        static double SignOf(double x) => x < 0 ? -1 : 1;

        static bool IsFinite(Vector3 v) => FluidSettings.IsFinite(v.X) && FluidSettings.IsFinite(v.Y) && FluidSettings.IsFinite(v.Z);
    }
}
