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

        /// <summary>The warm start of the constant-density solve is kept where rho~* is above 1 minus this (WARM_START_SLACK).</summary>
        public const double WarmStartSlack = 0.01;

        // Per step: rho~_i, F_i = 1 / D_i (0 for the divergence solve where sparse), the colliders' G_b(i) and
        // sum_b v_b . G_b(i), the corrections c_i, the non-pressure accelerations and the faces near each particle.
        readonly double[] volumes, fluidVolumes, factors, divergenceFactors, corrections, wallFluxes;
        readonly Double3[] wallGradients, accelerations;
        readonly MirrorWalls[] mirrors;
        readonly double volume;
        readonly int sparseNeighbours;
        // The share of each Jacobi correction both solves take (DfsphConstants.Relaxation), rounded to float as the GPU gets it.
        readonly double relaxation;
        Neighbour[][] rows;

        public DfsphReference(FluidScene scene) : base(scene)
        {
            dfsph = Settings.Dfsph;
            Kappa = new double[Count];
            KappaV = new double[Count];
            ColliderImpulses = new Double3[Colliders.Length];
            ColliderAngularImpulses = new Double3[Colliders.Length];
            volumes = new double[Count];
            fluidVolumes = new double[Count];
            factors = new double[Count];
            divergenceFactors = new double[Count];
            corrections = new double[Count];
            wallFluxes = new double[Count];
            wallGradients = new Double3[Count];
            accelerations = new Double3[Count];
            mirrors = new MirrorWalls[Count];
            double ratio = Settings.SmoothingRadius / Settings.ParticleSpacing;
            volume = (float)(Volume / CubicLattice.KernelSum(ratio));
            sparseNeighbours = DfsphSettings.SparseNeighbours(ratio);
            relaxation = (float)DfsphConstants.RelaxationFor(ratio);
            var start = new System.Collections.Generic.List<System.Numerics.Vector3>();
            foreach (Double3 x in Positions) start.Add(new System.Numerics.Vector3((float)x.X, (float)x.Y, (float)x.Z));
            float[] hydrostatic = HydrostaticStart.Pressures(start, Settings);
            for (int i = 0; i < Count; i++) Kappa[i] = hydrostatic[i];
        }

        /// <summary>The fluid's own share of each density of the last step, images and colliders left out (kg/m^3).</summary>
        public double FluidDensity(int i) => RestDensity * fluidVolumes[i];

        /// <summary>Applies of the last step's divergence-free solve after its warm start (0 when it is off).</summary>
        public int DivergenceIterations { get; private set; }

        /// <summary>The divergence-free solve's final error eta_v = dt mean_i r_i (Residual), dt of the step before.</summary>
        public double DivergenceError { get; private set; }

        /// <summary>Applies of the last step's constant-density solve after its warm start.</summary>
        public int DensityIterations { get; private set; }

        /// <summary>The constant-density solve's final error eta = mean_i r_i (Residual).</summary>
        public double DensityError { get; private set; }

        /// <summary>The largest |a| that the last step's constant-density solve gave a particle, (v - v*) / dt (m/s^2).</summary>
        public double PressureAccelerationPeak { get; private set; }

        protected override double Substep()
        {
            ComputeDensityAndFactor();

            if (dfsph.DivergenceSolve)
                (DivergenceIterations, DivergenceError) = Solve(KappaV, divergence: true, LastTimeStep);
            else
                (DivergenceIterations, DivergenceError) = (0, 0);

            for (int i = 0; i < Count; i++)
            {
                Double3 forces = NonPressureAcceleration(i, rows[i]);
                Forces[i] = Densities[i] * forces;
                accelerations[i] = Gravity + forces;
            }

            // No sound speed: the incompressible solve has no acoustic limit, only the CFL condition on velocity.
            double dt = ChooseTimeStep(0, accelerations, PressureAccelerationPeak);
            for (int i = 0; i < Count; i++)
                Velocities[i] += dt * accelerations[i];

            var predicted = (Double3[])Velocities.Clone();
            (DensityIterations, DensityError) = Solve(Kappa, divergence: false, dt);
            PressureAccelerationPeak = 0;
            for (int i = 0; i < Count; i++)
                PressureAccelerationPeak = Math.Max(PressureAccelerationPeak, (Velocities[i] - predicted[i]).Length / dt);
            for (int i = 0; i < Count; i++)
                Pressures[i] = Kappa[i] * Densities[i] * Densities[i] / RestDensity;

            // The reaction to the two solves' boundary terms, the velocity change -(kappa_v + dt K) G_b of each particle.
            for (int k = 0; k < Colliders.Length; k++)
            for (int i = 0; i < Count; i++)
            {
                Double3 share = Boundaries.GradientShare(Positions[i], Colliders, k, H, WallOffset, WallContactReach, out Double3 surface);
                Double3 impulse = Mass * (KappaV[i] + dt * Kappa[i]) * share;
                ColliderImpulses[k] += impulse;
                ColliderAngularImpulses[k] += Double3.Cross(surface - new Double3(Colliders[k].Center), impulse);
            }

            Contact(dt);
            Move(dt);
            return dt;
        }

        // Step 7's velocity-level contact (Advect of Integrate.compute): the speed at which a particle closes on a collider's
        // surface or a face limited so that it comes no nearer than the contact margin over dt; the colliders take the reaction.
        void Contact(double dt)
        {
            double margin = (float)(FluidConstants.ContactMarginShare * Settings.ParticleSpacing);
            var lo = new Double3(Container.Min);
            var hi = new Double3(Container.Max);
            for (int i = 0; i < Count; i++)
            {
                Double3 x = Positions[i], v = Velocities[i];
                for (int k = 0; k < Colliders.Length; k++)
                {
                    var (d, normal) = Colliders[k].SignedDistance(x);
                    if (d >= H) continue;
                    double vn = Double3.Dot(v - Colliders[k].SurfaceVelocity(x - Math.Max(d, 0) * normal), normal);
                    double least = Math.Min(-(d - margin) / dt, 0);
                    if (vn >= least) continue;
                    Double3 dv = (least - vn) * normal;
                    v += dv;
                    Boundaries.GradientShare(x, Colliders, k, H, WallOffset, WallContactReach, out Double3 surface);
                    ColliderImpulses[k] -= Mass * dv;
                    ColliderAngularImpulses[k] -= Double3.Cross(surface - new Double3(Colliders[k].Center), Mass * dv);
                }
                double Face(double c, double u, double low, double high)
                {
                    u = Math.Max(u, Math.Min(-(c - low - margin) / dt, 0));
                    return Math.Min(u, Math.Max((high - c - margin) / dt, 0));
                }
                Velocities[i] = new Double3(Face(x.X, v.X, lo.X, hi.X), Face(x.Y, v.Y, lo.Y, hi.Y), Face(x.Z, v.Z, lo.Z, hi.Z));
            }
        }

        // Step 1. D_i is alpha_i of Bender & Koschier 2017 (eq. 8) for the density normalised by rho0: the response of i's
        // compression rate to its own correction, through itself, its images and its neighbours.
        void ComputeDensityAndFactor()
        {
            rows = FindNeighbours();
            for (int i = 0; i < Count; i++)
            {
                BoundarySample wall = Boundaries.SampleColliders(Positions[i], Colliders, H, WallOffset, WallContactReach);
                MirrorWalls m = mirrors[i] = new MirrorWalls(Positions[i], Container, H);
                wallGradients[i] = wall.Gradient;
                wallFluxes[i] = wall.Flux;

                double fluid = volume * Kernel.W(0), images = 0;
                Double3 g = wall.Gradient;
                double squares = 0;
                int count = 0;
                void Add(Double3 xij, ref double sum)
                {
                    double r = xij.Length;
                    sum += volume * Kernel.W(r);
                    Double3 gj = volume * Kernel.Gradient(xij, r);
                    g += gj;
                    squares += Double3.Dot(gj, gj);
                    count++;
                }
                foreach (Neighbour n in rows[i])
                {
                    Add(n.Xij, ref fluid);
                    if (!m.Any) continue;
                    for (int subset = 1; subset < MirrorWalls.Subsets; subset++)
                    {
                        if (!m.Mirrored(subset)) continue;
                        Double3 d = Positions[i] - m.Image(Positions[n.J], subset);
                        if (d.Length < H) Add(d, ref images);
                    }
                }
                for (int subset = 1; subset < MirrorWalls.Subsets && m.Any; subset++)
                {
                    if (!m.Mirrored(subset)) continue;
                    Double3 d = Positions[i] - m.Image(Positions[i], subset);
                    double r = d.Length;
                    images += volume * Kernel.W(r);
                    g += 2 * volume * Kernel.Gradient(d, r);
                }
                fluidVolumes[i] = fluid;
                volumes[i] = fluid + images + wall.VolumeFraction;
                Densities[i] = RestDensity * volumes[i];
                double dsum = Double3.Dot(g, g) + squares;
                factors[i] = dsum > 1e-6 / (H * H) ? 1 / dsum : 0;
                divergenceFactors[i] = count >= sparseNeighbours ? factors[i] : 0;
            }
        }

        // Steps 2 and 6: projected, relaxed Jacobi iterations of Bender & Koschier 2017, alg. 2 (divergence) and alg. 3
        // (density). Begin gates the warm start on this step's rate; the warm start's apply is not counted. Either
        // solve ends with kappa the sum of every c it applied, the next step's warm start.
        (int iterations, double error) Solve(double[] kappa, bool divergence, double dt)
        {
            double share = divergence ? dfsph.DivergenceWarmStart : dfsph.WarmStart;
            for (int i = 0; i < Count; i++)
            {
                double rate = Rate(i);
                bool compresses = divergence ? rate > 0 : volumes[i] + dt * rate > 1 - WarmStartSlack;
                corrections[i] = compresses ? share * kappa[i] : 0;
            }
            if (share > 0)
                Apply(divergence ? 1 : dt);
            Array.Copy(corrections, kappa, Count);

            int minimum = divergence ? dfsph.MinDivergenceIterations : dfsph.MinDensityIterations;
            double tolerance = divergence ? dfsph.MaxDivergenceError : dfsph.MaxDensityError;
            for (int iterations = 0; ; iterations++)
            {
                double error = Residual(kappa, divergence, dt, iterations);
                if ((error <= tolerance && iterations >= minimum) || iterations >= dfsph.MaxIterations)
                    return (iterations, error);
                Apply(divergence ? 1 : dt);
                for (int i = 0; i < Count; i++)
                    kappa[i] += corrections[i];
            }
        }

        // v_i -= scale (sum_j V (c_i + c_j) grad W_ij over the neighbours, their images and i's own + c_i G_b): the change
        // depends on c only, so v can be updated in place.
        void Apply(double scale)
        {
            var dvs = new Double3[Count];
            for (int i = 0; i < Count; i++)
            {
                double ci = corrections[i];
                MirrorWalls m = mirrors[i];
                Double3 dv = ci * wallGradients[i];
                foreach (Neighbour n in rows[i])
                {
                    double cij = ci + corrections[n.J];
                    dv += volume * cij * n.Gradient;
                    if (!m.Any) continue;
                    for (int subset = 1; subset < MirrorWalls.Subsets; subset++)
                    {
                        if (!m.Mirrored(subset)) continue;
                        Double3 d = Positions[i] - m.Image(Positions[n.J], subset);
                        double r = d.Length;
                        if (r < H) dv += volume * cij * Kernel.Gradient(d, r);
                    }
                }
                for (int subset = 1; subset < MirrorWalls.Subsets && m.Any; subset++)
                {
                    if (!m.Mirrored(subset)) continue;
                    Double3 d = Positions[i] - m.Image(Positions[i], subset);
                    dv += volume * 2 * ci * Kernel.Gradient(d, d.Length);
                }
                dvs[i] = dv;
            }
            for (int i = 0; i < Count; i++)
                Velocities[i] -= scale * dvs[i];
        }

        // D rho~_i / Dt = sum_j V v_ij . grad W_ij over the neighbours, their images (velocities mirrored) and i's own,
        // plus (v_i - v_b) . G_b of the colliders.
        double Rate(int i)
        {
            MirrorWalls m = mirrors[i];
            Double3 vi = Velocities[i];
            double rate = Double3.Dot(vi, wallGradients[i]) - wallFluxes[i];
            foreach (Neighbour n in rows[i])
            {
                rate += volume * Double3.Dot(vi - Velocities[n.J], n.Gradient);
                if (!m.Any) continue;
                for (int subset = 1; subset < MirrorWalls.Subsets; subset++)
                {
                    if (!m.Mirrored(subset)) continue;
                    Double3 d = Positions[i] - m.Image(Positions[n.J], subset);
                    double r = d.Length;
                    if (r < H) rate += volume * Double3.Dot(vi - MirrorWalls.ImageVelocity(Velocities[n.J], subset), Kernel.Gradient(d, r));
                }
            }
            for (int subset = 1; subset < MirrorWalls.Subsets && m.Any; subset++)
            {
                if (!m.Mirrored(subset)) continue;
                Double3 d = Positions[i] - m.Image(Positions[i], subset);
                rate += volume * Double3.Dot(vi - MirrorWalls.ImageVelocity(vi, subset), Kernel.Gradient(d, d.Length));
            }
            return rate;
        }

        /// <summary>
        /// omega of the Chebyshev semi-iteration for the round (ChebyshevWeight of Dfsph.compute): 1 up to ChebyshevStart
        /// and when ChebyshevRho is 0, then 2 cosh(k t) / (rho cosh((k + 1) t)), cosh t = 1 / rho, k rounds after the start.
        /// </summary>
        public double ChebyshevWeight(int round)
        {
            double rho = dfsph.ChebyshevRho;
            if (rho <= 0 || round <= dfsph.ChebyshevStart) return 1;
            double e = (1 - Math.Sqrt(1 - rho * rho)) / rho;
            double a = Math.Pow(e, 2.0 * (round - dfsph.ChebyshevStart));
            return 2 / rho * e * (1 + a) / (1 + a * e * e);
        }

        /// <summary>The most compression a substep of dt takes back (MAX_STEP_DECOMPRESSION, MAX_DECOMPRESSION_RATE of Dfsph.compute).</summary>
        public static double Decompression(double dt) => Math.Min(DfsphConstants.MaxStepDecompression, DfsphConstants.MaxDecompressionRate * dt);

        /// <summary>The Jacobi share of particle i: omega min(1, FullSharePacking rho0 / rho_i) by the fluid's own density (LocalRelaxation of Dfsph.compute).</summary>
        double LocalRelaxation(int i) => relaxation * Math.Min(1, DfsphConstants.FullSharePacking / fluidVolumes[i]);

        /// <summary>
        /// The residual of a projected solve at pressure kappa: |error| where kappa &gt; 0, max(error, 0) where it is 0
        /// (Complementarity of Dfsph.compute).
        /// </summary>
        public static double Complementarity(double error, double kappa) => kappa > 0 ? Math.Abs(error) : Math.Max(error, 0);

        // The rate, the residual r_i and the next c_i of either solve: divergence c_i = omega rate_i F_i (0 where sparse),
        // density c_i = omega (rho~*_i - target_i) F_i / dt^2, target_i = max(1, rho~_i - min(0.1, 100 dt)) (DfsphConstants); neither below -kappa_i,
        // so the pressure may fall where the warm start overshot but never turns into tension (projected Jacobi).
        // Returns the error: dt mean r_i for the divergence solve, mean r_i for density.
        double Residual(double[] kappa, bool divergence, double dt, int round)
        {
            double sum = 0;
            var next = new double[Count];
            double w = ChebyshevWeight(round);
            for (int i = 0; i < Count; i++)
            {
                double rate = Rate(i);
                // corrections holds what the last apply applied: the semi-iteration's momentum.
                if (divergence)
                {
                    double f = divergenceFactors[i];
                    next[i] = Math.Max(w * LocalRelaxation(i) * rate * f + (w - 1) * corrections[i], -kappa[i]);
                    if (f > 0) sum += Complementarity(rate, kappa[i]);
                }
                else
                {
                    double error = volumes[i] + dt * rate - Math.Max(1, volumes[i] - Decompression(dt));
                    next[i] = Math.Max(w * LocalRelaxation(i) * error * factors[i] / (dt * dt) + (w - 1) * corrections[i], -kappa[i]);
                    sum += Complementarity(error, kappa[i]);
                }
            }
            Array.Copy(next, corrections, Count);
            return sum / Count * (divergence ? dt : 1);
        }
    }
}
