using System.Numerics;

namespace Rill.Sph.Core
{
    /// <summary>
    /// Two-way coupling on the host: each substep the fluid pushes the bodies (their summed impulses), the bodies'
    /// new velocities move the fluid in the next one. The bodies are the solver's first colliders, in order; its
    /// other colliders stay as they are. Reads back every substep: for tests and validation, not for a game.
    /// </summary>
    public sealed class RigidBodies
    {
        readonly FluidSolver solver;
        readonly RigidBody[] bodies;
        readonly Vector3 gravity;
        readonly Vector3[] impulses, angularImpulses;

        public RigidBodies(FluidSolver solver, params RigidBody[] bodies)
        {
            this.solver = solver;
            this.bodies = bodies;
            gravity = solver.Settings.Gravity;
            FluidCollider[] colliders = solver.ReadColliders();
            for (int k = 0; k < bodies.Length; k++)
                colliders[k] = bodies[k].Collider;
            solver.SetColliders(colliders);
            impulses = new Vector3[colliders.Length];
            angularImpulses = new Vector3[colliders.Length];
            solver.ReadColliderImpulses(impulses, angularImpulses);
        }

        public RigidBody this[int k] => bodies[k];

        public void Step(int substeps = 1)
        {
            for (int s = 0; s < substeps; s++)
            {
                double start = solver.SimulatedTime;
                solver.Step();
                double dt = solver.SimulatedTime - start;
                solver.ReadColliderImpulses(impulses, angularImpulses);
                FluidCollider[] colliders = solver.ReadColliders();
                for (int k = 0; k < bodies.Length; k++)
                {
                    bodies[k].Collider.Center = colliders[k].Center;
                    bodies[k].Collider.Rotation = colliders[k].Rotation;
                    bodies[k].Advance(dt, gravity, impulses[k], angularImpulses[k]);
                    bodies[k].KeepInside(solver.Container);
                    colliders[k] = bodies[k].Collider;
                }
                solver.SetColliders(colliders);
            }
        }
    }
}
