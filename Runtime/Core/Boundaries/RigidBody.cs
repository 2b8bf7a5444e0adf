using System;
using System.Numerics;

namespace Rill.Sph.Core
{
    /// <summary>
    /// A solid of uniform density that the fluid moves: a collider with a mass and an inertia, stepped on the CPU
    /// from the impulses the GPU summed (FluidSolver.ReadColliderImpulses). The minimal integrator of issue 9 for
    /// tests and validation; in Unity a Rigidbody takes the impulses instead.
    /// </summary>
    public sealed class RigidBody
    {
        /// <summary>Its shape, pose and velocities, with ReportsForce on.</summary>
        public FluidCollider Collider;
        public readonly double Mass;
        /// <summary>Principal moments of inertia about the centre along the collider's own axes (kg m^2).</summary>
        public readonly Double3 Inertia;
        /// <summary>Keeps the rotation as it is, as Unity's Rigidbody.freezeRotation does.</summary>
        public bool FreezeRotation;

        RigidBody(FluidCollider collider, double mass, Double3 inertia)
        {
            Collider = collider.Reporting();
            Mass = mass;
            Inertia = inertia;
        }

        /// <summary>A uniform solid of the collider's shape and the given density (kg/m^3).</summary>
        public static RigidBody Solid(FluidCollider shape, double density)
        {
            if (!(density > 0) || double.IsInfinity(density))
                throw new ArgumentOutOfRangeException(nameof(density), density, "a density > 0 kg/m^3");
            double x = shape.Extents.X, y = shape.Extents.Y, z = shape.Extents.Z;
            switch (shape.Shape)
            {
                case ColliderShape.Box:
                {
                    double m = density * 8 * x * y * z;
                    return new RigidBody(shape, m, new Double3(m * (y * y + z * z) / 3, m * (x * x + z * z) / 3, m * (x * x + y * y) / 3));
                }
                case ColliderShape.Sphere:
                {
                    double m = density * 4.0 / 3.0 * Math.PI * x * x * x, i = 0.4 * m * x * x;
                    return new RigidBody(shape, m, new Double3(i, i, i));
                }
                default:
                {
                    // A cylinder of length 2y between two hemispheres, about the centre (axis along local y).
                    double r = x, length = 2 * y;
                    double cylinder = density * Math.PI * r * r * length, caps = density * 4.0 / 3.0 * Math.PI * r * r * r;
                    double axial = cylinder * r * r / 2 + caps * 0.4 * r * r;
                    double across = cylinder * (length * length / 12 + r * r / 4) + caps * (0.4 * r * r + length * length / 4 + 3 * length * r / 8);
                    return new RigidBody(shape, cylinder + caps, new Double3(across, axial, across));
                }
            }
        }

        /// <summary>
        /// The body rests on the container's walls: its bounding box is put back inside and the velocity out of each
        /// face it touched is dropped. True if it had to.
        /// </summary>
        public bool KeepInside(Box container)
        {
            Vector3 reach = Reach();
            bool touched = false;
            float Keep(float x, float lo, float hi, ref float v)
            {
                if (x < lo) { touched = true; v = Math.Max(v, 0); return lo; }
                if (x > hi) { touched = true; v = Math.Min(v, 0); return hi; }
                return x;
            }
            Vector3 c = Collider.Center, v = Collider.Velocity;
            c.X = Keep(c.X, container.Min.X + reach.X, container.Max.X - reach.X, ref v.X);
            c.Y = Keep(c.Y, container.Min.Y + reach.Y, container.Max.Y - reach.Y, ref v.Y);
            c.Z = Keep(c.Z, container.Min.Z + reach.Z, container.Max.Z - reach.Z, ref v.Z);
            Collider.Center = c;
            Collider.Velocity = v;
            return touched;
        }

        // Half the size of the collider's world-space bounding box.
        Vector3 Reach()
        {
            Quaternion q = Quaternion.Normalize(Collider.Rotation);
            Vector3 e = Collider.Extents;
            Vector3 Abs(Vector3 a) => new Vector3(Math.Abs(a.X), Math.Abs(a.Y), Math.Abs(a.Z));
            switch (Collider.Shape)
            {
                case ColliderShape.Box:
                    return Abs(Vector3.Transform(new Vector3(e.X, 0, 0), q)) + Abs(Vector3.Transform(new Vector3(0, e.Y, 0), q))
                        + Abs(Vector3.Transform(new Vector3(0, 0, e.Z), q));
                case ColliderShape.Sphere:
                    return new Vector3(e.X);
                default:
                    return Abs(Vector3.Transform(new Vector3(0, e.Y, 0), q)) + new Vector3(e.X);
            }
        }

        /// <summary>
        /// One step of dt: the impulse and angular impulse the fluid gave over it, plus gravity, change the velocities
        /// (symplectic Euler; the gyroscopic term is left out). The pose is the solver's: it carried the collider along.
        /// </summary>
        public void Advance(double dt, Vector3 gravity, Vector3 impulse, Vector3 angularImpulse)
        {
            Collider.Velocity += (float)(1 / Mass) * impulse + (float)dt * gravity;
            if (FreezeRotation)
            {
                Collider.AngularVelocity = Vector3.Zero;
                return;
            }
            Quaternion q = Quaternion.Normalize(Collider.Rotation);
            Vector3 local = Vector3.Transform(angularImpulse, Quaternion.Conjugate(q));
            var spin = new Vector3((float)(local.X / Inertia.X), (float)(local.Y / Inertia.Y), (float)(local.Z / Inertia.Z));
            Collider.AngularVelocity += Vector3.Transform(spin, q);
        }
    }
}
