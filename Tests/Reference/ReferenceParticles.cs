using System;
using System.Collections.Generic;

namespace Rill.Sph.Core
{
    /// <summary>
    /// What the double-precision references of the cubic-spline methods (Wcsph, Dfsph) share: the
    /// particles of a scene, all-pairs neighbours, the container walls, Morris viscosity, the time step
    /// rule and the move with its counted clamp, each as written in Documentation~/methods.md. O(n^2),
    /// for test scenes of a few hundred particles.
    /// </summary>
    public abstract class ReferenceParticles
    {
        protected readonly FluidSettings Settings;
        protected readonly CubicSpline Kernel;
        protected readonly Box Container;
        /// <summary>The scene's colliders, carried along by their velocities step by step.</summary>
        public readonly FluidCollider[] Colliders;
        protected readonly double H, Mass, Volume, RestDensity;
        /// <summary>ContainerWalls.WallOffset of the spacing and h, rounded to float as the GPU gets it.</summary>
        protected readonly double WallOffset;
        /// <summary>ContainerWalls.ContactReach of the spacing, rounded to float as the GPU gets it.</summary>
        protected readonly double WallContactReach;
        protected readonly Double3 Gravity;

        public readonly Double3[] Positions;
        public readonly Double3[] Velocities;
        public readonly double[] Densities;
        public readonly double[] Pressures;

        /// <summary>Non-gravity force density of the last step; what it holds depends on the method.</summary>
        public readonly Double3[] Forces;

        protected ReferenceParticles(FluidScene scene)
        {
            scene.ThrowIfInvalid();
            Settings = scene.Settings.Clone();
            Container = scene.Container;
            Colliders = scene.Colliders.ToArray();
            H = Settings.SmoothingRadius;
            Kernel = new CubicSpline(H);
            WallOffset = (float)ContainerWalls.WallOffset(Settings.ParticleSpacing, H);
            WallContactReach = (float)ContainerWalls.ContactReach(Settings.ParticleSpacing);
            RestDensity = Settings.RestDensity;
            Volume = (double)Settings.ParticleSpacing * Settings.ParticleSpacing * Settings.ParticleSpacing;
            Mass = RestDensity * Volume;
            Gravity = new Double3(Settings.Gravity);
            LastTimeStep = Settings.TimeStep;

            List<FluidParticle> particles = ParticleLattice.Fill(scene);
            int n = particles.Count;
            Positions = new Double3[n];
            Velocities = new Double3[n];
            Densities = new double[n];
            Pressures = new double[n];
            Forces = new Double3[n];
            for (int i = 0; i < n; i++)
            {
                Positions[i] = new Double3(particles[i].Position);
                Velocities[i] = new Double3(particles[i].Velocity);
            }
        }

        public int Count => Positions.Length;

        /// <summary>dt of the last step; TimeStep before the first.</summary>
        public double LastTimeStep { get; private set; }

        /// <summary>Particles the clamp has caught since the start, each counted once per step.</summary>
        public long Penetrations { get; private set; }

        public void Step(int steps = 1)
        {
            for (int s = 0; s < steps; s++)
                LastTimeStep = Substep();
        }

        /// <summary>One substep of the method; returns its dt.</summary>
        protected abstract double Substep();

        /// <summary>A particle j within h of i (j != i): x_ij and grad_i W_ij.</summary>
        protected readonly struct Neighbour
        {
            public readonly int J;
            public readonly Double3 Xij, Gradient;
            public readonly double R;

            public Neighbour(int j, Double3 xij, double r, Double3 gradient)
            {
                J = j;
                Xij = xij;
                R = r;
                Gradient = gradient;
            }
        }

        /// <summary>Every j != i with r &lt; h, by brute force over all pairs (the GPU's grid visits the same set).</summary>
        protected Neighbour[][] FindNeighbours()
        {
            var rows = new Neighbour[Count][];
            var row = new List<Neighbour>();
            for (int i = 0; i < Count; i++)
            {
                row.Clear();
                for (int j = 0; j < Count; j++)
                {
                    if (j == i) continue;
                    Double3 xij = Positions[i] - Positions[j];
                    double r = xij.Length;
                    if (r < H) row.Add(new Neighbour(j, xij, r, Kernel.Gradient(xij, r)));
                }
                rows[i] = row.ToArray();
            }
            return rows;
        }

        /// <summary>sum_j W_ij over the neighbours and i itself (r = 0).</summary>
        protected double KernelSum(Neighbour[] row)
        {
            double sum = Kernel.W(0);
            foreach (Neighbour n in row) sum += Kernel.W(n.R);
            return sum;
        }

        /// <summary>The force modules' accelerations (NonPressureForces), each module's reference term: viscosity.</summary>
        protected Double3 NonPressureAcceleration(int i, Neighbour[] row) => ViscousAcceleration(i, row);

        /// <summary>
        /// ViscosityModule: Morris, Fox &amp; Zhu 1997, eq. 8 with a constant mu: sum_j m (2 mu / (rho_i rho_j)) (x_ij . grad W_ij) /
        /// (r^2 + 0.01 h^2) v_ij. Zero without viscosity; the walls are slip walls.
        /// </summary>
        protected Double3 ViscousAcceleration(int i, Neighbour[] row)
        {
            if (Settings.Viscosity <= 0) return Double3.Zero;
            double mu = Settings.Viscosity;
            Double3 a = Double3.Zero;
            foreach (Neighbour n in row)
            {
                double slope = Double3.Dot(n.Xij, n.Gradient) / (n.R * n.R + 0.01 * H * H);
                a += Mass * 2 * mu / (Densities[i] * Densities[n.J]) * slope * (Velocities[i] - Velocities[n.J]);
            }
            return a;
        }

        /// <summary>
        /// methods.md "Dfsph" step 4: min(TimeStep, lambda h / (c + max|v|), lambda sqrt(h / max|a|),
        /// 0.125 h^2 / nu) with AdaptiveTimeStep (Morris et al. 1997, sec. 2.4), else TimeStep; max|a| also
        /// over the last step's pressure accelerations, for a method that solves for its pressure.
        /// </summary>
        protected double ChooseTimeStep(double soundSpeed, Double3[] accelerations, double pressureAcceleration = 0)
        {
            double dt = Settings.TimeStep;
            if (!Settings.AdaptiveTimeStep) return dt;

            double maxSpeed = 0, maxAcceleration = pressureAcceleration, closing = 0;
            bool walls = Settings.Method == PressureMethod.Dfsph;
            double s = Settings.ParticleSpacing;
            var lo = new Double3(Container.Min);
            var hi = new Double3(Container.Max);
            for (int i = 0; i < Count; i++)
            {
                maxSpeed = Math.Max(maxSpeed, Velocities[i].Length);
                maxAcceleration = Math.Max(maxAcceleration, accelerations[i].Length);
                if (!walls) continue;
                for (int axis = 0; axis < 3; axis++)
                {
                    double x = Positions[i][axis], v = Velocities[i][axis];
                    double below = Math.Max(x - lo[axis], 0), above = Math.Max(hi[axis] - x, 0);
                    if (below < H) closing = Math.Max(closing, -v / (2 * below + s));
                    if (above < H) closing = Math.Max(closing, v / (2 * above + s));
                }
            }
            double lambda = Settings.CourantNumber, length = Settings.CourantLength;
            dt = Math.Min(dt, Settings.ViscousTimeLimit);
            if (soundSpeed + maxSpeed > 0) dt = Math.Min(dt, lambda * length / (soundSpeed + maxSpeed));
            if (maxAcceleration > 0) dt = Math.Min(dt, lambda * Math.Sqrt(0.5 * length / maxAcceleration));
            if (closing > 0) dt = Math.Min(dt, lambda / closing);
            return dt;
        }

        protected BoundarySample SampleBoundaries(int i) => Boundaries.Sample(Positions[i], Container, Colliders, H, WallOffset, WallContactReach);

        /// <summary>
        /// x += dt v, then the safety net: a particle inside a collider is put back on its surface, a coordinate
        /// outside the box back on the face, the velocity into each reflected with Restitution; each particle so
        /// caught is a penetration. Then the colliders move by dt.
        /// </summary>
        protected void Move(double dt)
        {
            for (int i = 0; i < Count; i++)
            {
                Double3 x = Positions[i] + dt * Velocities[i], v = Velocities[i];
                bool caught = Boundaries.Collide(ref x, ref v, Colliders, Settings.Restitution);
                double x0 = x.X, x1 = x.Y, x2 = x.Z, v0 = v.X, v1 = v.Y, v2 = v.Z;
                caught |= Clamp(ref x0, ref v0, Container.Min.X, Container.Max.X);
                caught |= Clamp(ref x1, ref v1, Container.Min.Y, Container.Max.Y);
                caught |= Clamp(ref x2, ref v2, Container.Min.Z, Container.Max.Z);
                if (caught) Penetrations++;
                Positions[i] = new Double3(x0, x1, x2);
                Velocities[i] = new Double3(v0, v1, v2);
            }
            for (int k = 0; k < Colliders.Length; k++)
                Colliders[k] = Colliders[k].Advanced(dt);
        }

        bool Clamp(ref double x, ref double v, double lo, double hi)
        {
            if (x < lo)
            {
                x = lo;
                if (v < 0) v = -Settings.Restitution * v;
                return true;
            }
            if (x > hi)
            {
                x = hi;
                if (v > 0) v = -Settings.Restitution * v;
                return true;
            }
            return false;
        }
    }
}
