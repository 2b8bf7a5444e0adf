using System;

namespace Rill.Sph.Core
{
    /// <summary>
    /// Divergence-free SPH (Bender &amp; Koschier 2015, 2017) in double precision over all pairs, steps 1-7
    /// of Documentation~/methods.md ("Dfsph"): the test oracle of Shaders/Methods/Dfsph. Pressure acts
    /// through the two velocity solves, so Forces holds the viscous force density rho_i a_visc,i only,
    /// and Pressures the constant-density solve's p_i = K_i rho_i^2 / rho0.
    /// </summary>
    public sealed class DfsphReference : ReferenceParticles
    {
        readonly DfsphSettings dfsph;

        /// <summary>Warm start of the constant-density solve, kappa_i (m^2/s^2): what the GPU keeps in Positions.w.</summary>
        public readonly double[] Kappa;

        /// <summary>The divergence-free solve's sum of every c it applied in the last step (m^2/s): its impulse, not a warm start.</summary>
        public readonly double[] KappaV;

        /// <summary>Per collider since the start: the fluid's impulse on it and its angular impulse about its centre (ColliderForces.compute).</summary>
        public readonly Double3[] ColliderImpulses, ColliderAngularImpulses;

        /// <summary>
        /// A substep removes at most this much compression (MAX_STEP_DECOMPRESSION of Dfsph.compute): the solve aims
        /// at max(1, rho~_i - 0.1), so a particle far over rest density is relaxed over several steps.
        /// </summary>
        public const double MaxStepDecompression = 0.1;

        /// <summary>Half of each Jacobi correction of the constant-density solve (RELAXATION of Dfsph.compute).</summary>
        public const double Relaxation = 0.5;

        // Per step: rho~_i, F_i = 1 / D_i, the boundaries' G_b(i) and sum_b v_b . G_b(i), the corrections c_i and the
        // non-pressure accelerations.
        readonly double[] volumes, factors, corrections, wallFluxes;
        readonly Double3[] wallGradients, accelerations;
        Neighbour[][] rows;

        public DfsphReference(FluidScene scene) : base(scene)
        {
            dfsph = Settings.Dfsph;
            Kappa = new double[Count];
            KappaV = new double[Count];
            ColliderImpulses = new Double3[Colliders.Length];
            ColliderAngularImpulses = new Double3[Colliders.Length];
            volumes = new double[Count];
            factors = new double[Count];
            corrections = new double[Count];
            wallFluxes = new double[Count];
            wallGradients = new Double3[Count];
            accelerations = new Double3[Count];
        }

        /// <summary>Applies of the last step's divergence-free solve after its warm start (0 when it is off).</summary>
        public int DivergenceIterations { get; private set; }

        /// <summary>The divergence-free solve's final error eta_v = dt mean_i max(D rho~_i / Dt, 0), dt of the step before.</summary>
        public double DivergenceError { get; private set; }

        /// <summary>Applies of the last step's constant-density solve after its warm start.</summary>
        public int DensityIterations { get; private set; }

        /// <summary>The constant-density solve's final error eta = mean_i max(rho~*_i - 1, 0), the predicted mean compression.</summary>
        public double DensityError { get; private set; }

        protected override double Substep()
        {
            ComputeDensityAndFactor();

            if (dfsph.DivergenceSolve)
                (DivergenceIterations, DivergenceError) = Solve(KappaV, divergence: true, LastTimeStep);
            else
                (DivergenceIterations, DivergenceError) = (0, 0);

            for (int i = 0; i < Count; i++)
            {
                Double3 viscous = ViscousAcceleration(i, rows[i]);
                Forces[i] = Densities[i] * viscous;
                accelerations[i] = Gravity + viscous;
            }

            // No sound speed: the incompressible solve has no acoustic limit, only the CFL condition on velocity.
            double dt = ChooseTimeStep(0, accelerations);
            for (int i = 0; i < Count; i++)
                Velocities[i] += dt * accelerations[i];

            (DensityIterations, DensityError) = Solve(Kappa, divergence: false, dt);
            for (int i = 0; i < Count; i++)
                Pressures[i] = Kappa[i] * Densities[i] * Densities[i] / RestDensity;

            // The reaction to the two solves' boundary terms, the velocity change -(kappa_v + dt K) G_b of each particle.
            for (int k = 0; k < Colliders.Length; k++)
            for (int i = 0; i < Count; i++)
            {
                Double3 share = Boundaries.GradientShare(Positions[i], Container, Colliders, k, H, WallOffset, WallContactReach, out Double3 surface);
                Double3 impulse = Mass * (KappaV[i] + dt * Kappa[i]) * share;
                ColliderImpulses[k] += impulse;
                ColliderAngularImpulses[k] += Double3.Cross(surface - new Double3(Colliders[k].Center), impulse);
            }

            Move(dt);
            return dt;
        }

        // Step 1. D_i is alpha_i of Bender & Koschier 2017 (eq. 8) for the density normalised by rho0:
        // the response of i's compression rate to its own correction, through itself and its neighbours.
        void ComputeDensityAndFactor()
        {
            rows = FindNeighbours();
            for (int i = 0; i < Count; i++)
            {
                BoundarySample wall = SampleBoundaries(i);
                Double3 wallGradient = wall.Gradient;
                wallGradients[i] = wallGradient;
                wallFluxes[i] = wall.Flux;
                volumes[i] = Volume * KernelSum(rows[i]) + wall.VolumeFraction;
                Densities[i] = RestDensity * volumes[i];

                Double3 g = wallGradient;
                double squares = 0;
                foreach (Neighbour n in rows[i])
                {
                    Double3 gj = Volume * n.Gradient;
                    g += gj;
                    squares += Double3.Dot(gj, gj);
                }
                double d = Double3.Dot(g, g) + squares;
                factors[i] = d > 1e-6 / (H * H) ? 1 / d : 0;
            }
        }

        // Steps 2 and 6: Jacobi iterations of Bender & Koschier 2017, alg. 2 (divergence) and alg. 3 (density).
        // Returns the applies after the warm start and the error of the last residual. The density solve
        // starts from WarmStart times kappa; the divergence-free solve starts cold. Either ends with kappa the
        // sum of every c it applied; the density solve's is the next step's warm start.
        (int iterations, double error) Solve(double[] kappa, bool divergence, double dt)
        {
            if (divergence)
            {
                Array.Clear(corrections, 0, Count);
                Array.Clear(kappa, 0, Count);
            }
            else
            {
                for (int i = 0; i < Count; i++)
                    corrections[i] = dfsph.WarmStart * kappa[i];
                if (dfsph.WarmStart > 0)
                    Apply(dt);
                Array.Copy(corrections, kappa, Count);
            }

            int minimum = divergence ? dfsph.MinDivergenceIterations : dfsph.MinDensityIterations;
            double tolerance = divergence ? dfsph.MaxDivergenceError : dfsph.MaxDensityError;
            for (int iterations = 0; ; iterations++)
            {
                double error = Residual(kappa, divergence, dt);
                if ((error <= tolerance && iterations >= minimum) || iterations >= dfsph.MaxIterations)
                    return (iterations, error);
                Apply(divergence ? 1 : dt);
                for (int i = 0; i < Count; i++)
                    kappa[i] += corrections[i];
            }
        }

        // v_i -= scale (sum_j V (c_i + c_j) grad W_ij + c_i G_b): symmetric in i and j, so momentum is kept
        // apart from what the walls take. The change depends on c only, so v can be updated in place.
        void Apply(double scale)
        {
            for (int i = 0; i < Count; i++)
            {
                double ci = corrections[i];
                Double3 dv = ci * wallGradients[i];
                foreach (Neighbour n in rows[i])
                    dv += Volume * (ci + corrections[n.J]) * n.Gradient;
                Velocities[i] -= scale * dv;
            }
        }

        // The compression rate D rho~_i / Dt = sum_j V v_ij . grad W_ij + (v_i - v_b) . G_b, the
        // residual r_i (compression only: a free surface may expand) and the next c_i. Divergence: c_i = r_i F_i.
        // Density: c_i = Relaxation (rho~*_i - target_i) F_i / dt^2 of either sign, target_i = max(1, rho~_i - 0.1), but not below -kappa_i, so that the
        // pressure may fall where the warm start overshot but never turns into tension (projected Jacobi).
        // Returns the error: dt mean r_i for the divergence solve (c is then dt-free), mean r_i for density.
        double Residual(double[] kappa, bool divergence, double dt)
        {
            double sum = 0;
            for (int i = 0; i < Count; i++)
            {
                double rate = Double3.Dot(Velocities[i], wallGradients[i]) - wallFluxes[i];
                foreach (Neighbour n in rows[i])
                    rate += Volume * Double3.Dot(Velocities[i] - Velocities[n.J], n.Gradient);
                if (divergence)
                {
                    double r = Math.Max(rate, 0);
                    corrections[i] = r * factors[i];
                    sum += r;
                }
                else
                {
                    double error = volumes[i] + dt * rate - Math.Max(1, volumes[i] - MaxStepDecompression);
                    corrections[i] = Math.Max(Relaxation * error * factors[i] / (dt * dt), -kappa[i]);
                    sum += Math.Max(error, 0);
                }
            }
            return sum / Count * (divergence ? dt : 1);
        }
    }
}
