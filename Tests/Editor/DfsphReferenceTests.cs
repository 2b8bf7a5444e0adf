using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests
{
    public class DfsphReferenceTests
    {
        const float Spacing = 0.02f, H = 0.04f;
        static readonly double WallOffset = (float)ContainerWalls.WallOffset(Spacing, H);
        static readonly double ContactReach = (float)ContainerWalls.ContactReach(Spacing);
        // Dfsph's particle volume: s^3 over a cubic lattice's kernel sum at h = 2 s (FluidConstants.ParticleVolume).
        static readonly double VolumeOfOne = (float)((double)Spacing * Spacing * Spacing / CubicLattice.KernelSum(H / Spacing));

        static FluidScene Scene(Box container)
        {
            var scene = new FluidScene { Container = container, Jitter = 0, Settings = FluidSettings.Water() };
            scene.Settings.ParticleSpacing = Spacing;
            scene.Settings.SmoothingRadius = H;
            return scene;
        }

        // A 1 m box with the fluid at its centre: no wall is within h of any particle.
        static FluidScene OpenScene()
        {
            FluidScene scene = Scene(new Box(Vector3.Zero, Vector3.One));
            scene.Settings.Gravity = Vector3.Zero;
            scene.Settings.Viscosity = 0;
            return scene;
        }

        // n^3 particles on a lattice of the given spacing around the box centre, particle k moving with
        // velocity(x_k - centre, k).
        static void AddLattice(FluidScene scene, int n, float spacing, Func<Vector3, int, Vector3> velocity)
        {
            int k = 0;
            for (int z = 0; z < n; z++)
            for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++, k++)
            {
                Vector3 offset = (new Vector3(x, y, z) - new Vector3(0.5f * (n - 1))) * spacing;
                scene.Particles.Add(new FluidParticle(new Vector3(0.5f) + offset, velocity(offset, k)));
            }
        }

        static Vector3 AtRest(Vector3 offset, int k) => Vector3.Zero;

        // Each particle its own velocity of about 0.3 m/s, so that no Jacobi round can overshoot everywhere.
        static Vector3 Wobble(int k) => 0.3f * new Vector3(MathF.Sin(1.3f * k), MathF.Cos(2.1f * k), MathF.Sin(0.7f * k + 1));

        // The volume fraction rho~_i and the compression rate D rho~_i / Dt of methods.md, Dfsph steps 1 and 2,
        // recomputed here from the kernel and the walls for particles at x moving with v.
        static (double[] volume, double[] rate) VolumeAndRate(Double3[] x, Double3[] v, Box box)
        {
            var kernel = new CubicSpline(H);
            double volumeOfOne = VolumeOfOne;
            var volume = new double[x.Length];
            var rate = new double[x.Length];
            for (int i = 0; i < x.Length; i++)
            {
                var (wallVolume, wallGradient) = ContainerWalls.Sample(x[i], box, H, WallOffset, ContactReach);
                volume[i] = wallVolume;
                rate[i] = Double3.Dot(v[i], wallGradient);
                for (int j = 0; j < x.Length; j++)
                {
                    Double3 xij = x[i] - x[j];
                    double r = xij.Length;
                    volume[i] += volumeOfOne * kernel.W(r);
                    rate[i] += volumeOfOne * Double3.Dot(v[i] - v[j], kernel.Gradient(xij, r));
                }
            }
            return (volume, rate);
        }

        // The velocity change of methods.md's apply, -(sum_j V (K_i + K_j) grad W_ij + K_i G_b), for K per particle.
        static Double3[] PressureVelocityChange(Double3[] x, double[] k, Box box)
        {
            var kernel = new CubicSpline(H);
            double volumeOfOne = VolumeOfOne;
            var dv = new Double3[x.Length];
            for (int i = 0; i < x.Length; i++)
            {
                dv[i] = -k[i] * ContainerWalls.Sample(x[i], box, H, WallOffset, ContactReach).Gradient;
                for (int j = 0; j < x.Length; j++)
                {
                    Double3 xij = x[i] - x[j];
                    dv[i] -= volumeOfOne * (k[i] + k[j]) * kernel.Gradient(xij, xij.Length);
                }
            }
            return dv;
        }

        static double MeanCompression(DfsphReference r, double restDensity) => r.Densities.Average(d => Math.Max(d / restDensity - 1, 0));

        [Test]
        public void ALoneParticleFallsFreely()
        {
            // No neighbours and no walls: D_i = 0, so F_i = 0 and no solve touches it (without the guard,
            // c = 0 * infinity would be NaN). Symplectic Euler: v_n = n g dt, x_n = x_0 + g dt^2 n (n + 1) / 2.
            FluidScene scene = Scene(new Box(Vector3.Zero, Vector3.One));
            scene.Settings.AdaptiveTimeStep = false;
            scene.Settings.TimeStep = 0.001f;
            scene.Particles.Add(new FluidParticle(new Vector3(0.5f, 0.9f, 0.5f)));
            var reference = new DfsphReference(scene);
            reference.Step(100);
            double dt = scene.Settings.TimeStep, g = scene.Settings.Gravity.Y;
            Assert.That(reference.LastTimeStep, Is.EqualTo(dt));
            Assert.That(reference.Velocities[0].Y, Is.EqualTo(100 * g * dt).Within(1e-12));
            Assert.That(reference.Positions[0].Y, Is.EqualTo(0.9f + g * dt * dt * 100 * 101 / 2).Within(1e-12));
            Assert.That(reference.Velocities[0].X, Is.EqualTo(0.0));
            Assert.That(reference.Pressures[0], Is.EqualTo(0.0));
            Assert.That(reference.Kappa[0], Is.EqualTo(0.0));
            Assert.That(reference.KappaV[0], Is.EqualTo(0.0));
        }

        [Test]
        public void AFreeFallingBlockNeedsOnlyTheFewestIterations()
        {
            // Far from the walls every particle moves alike (v_ij = 0) and no lattice sum exceeds 1: there is
            // nothing to correct, so both solves stop after their minimum and the block falls as one particle.
            FluidScene scene = OpenScene();
            scene.Settings.Gravity = new Vector3(0, -9.81f, 0);
            AddLattice(scene, 5, Spacing, AtRest);
            var reference = new DfsphReference(scene);
            // Nothing holds the block up: the hydrostatic start (HydrostaticStart) is taken away by hand.
            Array.Clear(reference.Kappa, 0, reference.Count);
            double time = 0;
            for (int step = 0; step < 3; step++)
            {
                reference.Step();
                time += reference.LastTimeStep;
                Assert.That(reference.DivergenceIterations, Is.EqualTo(scene.Settings.Dfsph.MinDivergenceIterations));
                Assert.That(reference.DensityIterations, Is.EqualTo(scene.Settings.Dfsph.MinDensityIterations));
                // The particle volume makes the lattice's interior read rho0 to rounding.
                Assert.That(reference.DensityError, Is.EqualTo(0.0).Within(1e-7));
                Assert.That(reference.DivergenceError, Is.EqualTo(0.0).Within(1e-7));
            }
            Assert.That(reference.Densities.Max(), Is.LessThan(scene.Settings.RestDensity * (1 + 1e-9)));
            Assert.That(reference.Pressures.Max(), Is.EqualTo(0.0));
            // Corrections of rounding size only (the lattice reads rho0 to 1e-9): a hundredth of a millimetre per second at most.
            foreach (Double3 v in reference.Velocities)
                Assert.That(v.Y, Is.EqualTo(-9.81f * time).Within(1e-5));
        }

        [Test]
        public void TheConstantDensitySolveRemovesACompressionAndKeepsMomentum()
        {
            // A 5^3 lattice at 0.92 spacings (28 % compressed inside, 9 % on average), wobbling, no gravity: one
            // step must leave velocities whose predicted density error, recomputed here, is the reported error
            // and at most MaxDensityError. The symmetric correction (c_i + c_j) keeps the momentum.
            FluidScene scene = OpenScene();
            scene.Settings.Dfsph.MinDensityIterations = 0;
            AddLattice(scene, 5, 0.92f * Spacing, (offset, k) => Wobble(k));
            var reference = new DfsphReference(scene);
            Double3[] start = reference.Positions.ToArray();
            Double3 before = Double3.Zero;
            foreach (Double3 v in reference.Velocities) before += v;
            reference.Step();

            DfsphSettings dfsph = scene.Settings.Dfsph;
            Assert.That(MeanCompression(reference, scene.Settings.RestDensity), Is.GreaterThan(0.05));
            Assert.That(reference.DensityIterations, Is.GreaterThan(0).And.LessThan(dfsph.MaxIterations));
            Assert.That(reference.DensityError, Is.LessThanOrEqualTo(dfsph.MaxDensityError));

            double dt = reference.LastTimeStep;
            var (volume, rate) = VolumeAndRate(start, reference.Velocities, scene.Container);
            // The residual counts |error| where the particle carries pressure, the compression alone where it does not.
            double predicted = volume.Select((v, i) => DfsphReference.Complementarity(
                v + dt * rate[i] - Math.Max(1, v - DfsphReference.Decompression(dt)), reference.Kappa[i])).Average();
            Assert.That(predicted, Is.EqualTo(reference.DensityError).Within(1e-12));

            Double3 momentum = Double3.Zero;
            foreach (Double3 v in reference.Velocities) momentum += v;
            Assert.That(reference.Velocities.Max(v => v.Length), Is.GreaterThan(0.3), "the correction sets the block moving");
            Assert.That((momentum - before).Length, Is.LessThan(1e-12 * reference.Count));

            // The solve holds the density to first order in dt, and removes at most 0.1 of compression a step:
            // the particles 28 % over rest density come down by about that, the block's mean with them.
            double first = MeanCompression(reference, scene.Settings.RestDensity);
            reference.Step();
            double second = MeanCompression(reference, scene.Settings.RestDensity);
            TestContext.WriteLine($"mean compression {first:P2} -> {second:P2}");
            Assert.That(second, Is.LessThan(0.5 * first));
        }

        [Test]
        public void TheDivergenceSolveRemovesACompressionRate()
        {
            // A 5^3 lattice at rest spacing flowing inwards, v = -(5 / s) (x - centre) plus a wobble: the divergence-free solve
            // must leave a compression rate whose error dt mean max(D rho~ / Dt, 0), recomputed here with
            // the dt of the step before (TimeStep before the first), is the reported one and at most
            // MaxDivergenceError. The density solve is set to do nothing, so the velocities after the step
            // are those the divergence solve left.
            FluidScene scene = OpenScene();
            scene.Settings.Dfsph.MaxDensityError = 0.1f;
            scene.Settings.Dfsph.MinDensityIterations = 0;
            scene.Settings.Dfsph.MinDivergenceIterations = 0;
            AddLattice(scene, 5, Spacing, (offset, k) => -5f * offset + Wobble(k));
            var reference = new DfsphReference(scene);
            Double3[] start = reference.Positions.ToArray();
            reference.Step();

            DfsphSettings dfsph = scene.Settings.Dfsph;
            Assert.That(reference.DensityIterations, Is.EqualTo(0));
            Assert.That(reference.DivergenceIterations, Is.GreaterThan(0).And.LessThan(dfsph.MaxIterations));
            Assert.That(reference.DivergenceError, Is.GreaterThan(0).And.LessThanOrEqualTo(dfsph.MaxDivergenceError));

            // Only particles with SparseNeighbours or more count; where kappa_v > 0 an error of either sign does.
            var (_, rate) = VolumeAndRate(start, reference.Velocities, scene.Container);
            int sparse = DfsphSettings.SparseNeighbours(H / Spacing);
            double sum = 0;
            for (int i = 0; i < start.Length; i++)
                if (start.Where((xj, j) => j != i && (xj - start[i]).Length < H).Count() >= sparse)
                    sum += DfsphReference.Complementarity(rate[i], reference.KappaV[i]);
            Assert.That(scene.Settings.TimeStep * sum / start.Length, Is.EqualTo(reference.DivergenceError).Within(1e-12));
            Assert.That(reference.KappaV.Max(), Is.GreaterThan(0));
        }

        [Test]
        public void TheWarmStartsAreThePressuresThatActed()
        {
            // Every apply is linear in c, so all of a step's applies, warm start included, add up to one apply
            // with the stored sums: v_after = v_before - (sum_j V (K_i + K_j) grad W_ij + K_i G_b) with
            // K = kappa^v + dt kappa. Checked on a first step from rest and on a second that starts warm.
            FluidScene scene = OpenScene();
            scene.Settings.Dfsph.WarmStart = 0.5f;
            AddLattice(scene, 5, 0.92f * Spacing, AtRest);
            var reference = new DfsphReference(scene);
            for (int step = 0; step < 2; step++)
            {
                Double3[] x = reference.Positions.ToArray(), v = reference.Velocities.ToArray();
                reference.Step();
                double dt = reference.LastTimeStep;
                double[] k = reference.KappaV.Select((kv, i) => kv + dt * reference.Kappa[i]).ToArray();
                Double3[] dv = PressureVelocityChange(x, k, scene.Container);
                double scale = reference.Velocities.Max(u => u.Length);
                if (step == 0) Assert.That(reference.Kappa.Max(), Is.GreaterThan(0), "the compressed block is under pressure");
                for (int i = 0; i < reference.Count; i++)
                    Assert.That((reference.Velocities[i] - v[i] - dv[i]).Length, Is.LessThan(1e-9 * scale), $"step {step}, particle {i}");
                for (int i = 0; i < reference.Count; i++)
                    Assert.That(reference.Pressures[i], Is.EqualTo(reference.Kappa[i] * reference.Densities[i] * reference.Densities[i] / scene.Settings.RestDensity).Within(1e-9 * reference.Pressures.Max()));
            }
        }

        [Test]
        public void TheDensitySolveStartsFromItsWarmStartAndTheDivergenceSolveCold()
        {
            // A free-falling block with nothing to correct, given warm starts by hand: the constant-density solve
            // applies WarmStart times kappa first, and its projected corrections keep kappa >= 0; the divergence
            // solve ignores a kappa^v set by hand. The velocities change by the one apply of methods.md with
            // K = kappa^v + dt kappa (plus dt g).
            FluidScene scene = OpenScene();
            scene.Settings.Gravity = new Vector3(0, -9.81f, 0);
            scene.Settings.Dfsph.WarmStart = 0.5f;
            AddLattice(scene, 5, Spacing, AtRest);
            var reference = new DfsphReference(scene);
            for (int i = 0; i < reference.Count; i++)
            {
                reference.KappaV[i] = 1e-3 * (1 + i % 3);
                reference.Kappa[i] = 0.2 * (1 + i % 4);
            }
            double[] kappaV = reference.KappaV.ToArray(), kappa = reference.Kappa.ToArray();
            Double3[] x = reference.Positions.ToArray();
            reference.Step();

            double dt = reference.LastTimeStep;
            double[] k = reference.KappaV.Select((kv, i) => kv + dt * reference.Kappa[i]).ToArray();
            Double3[] dv = PressureVelocityChange(x, k, scene.Container);
            var fall = new Double3(0, dt * scene.Settings.Gravity.Y, 0);
            double spread = reference.Velocities.Max(v => (v - fall).Length);
            Assert.That(spread, Is.GreaterThan(1e-3), "the warm start pushes");
            for (int i = 0; i < reference.Count; i++)
            {
                Assert.That(reference.KappaV[i], Is.Not.EqualTo(kappaV[i]), "the divergence solve starts cold");
                Assert.That(reference.Kappa[i], Is.GreaterThanOrEqualTo(0.0));
                Assert.That((reference.Velocities[i] - fall - dv[i]).Length, Is.LessThan(1e-9 * spread), $"particle {i}");
            }
        }

        [Test]
        public void EverySolveOfABlockOnTheFloorConverges()
        {
            // 6^3 particles filling the floor of a box twice their height (a free surface above), gravity on.
            // Each step's solves must converge within MaxIterations to their error bounds.
            FluidScene scene = Scene(new Box(Vector3.Zero, new Vector3(6 * Spacing, 12 * Spacing, 6 * Spacing)));
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(6 * Spacing))));
            var reference = new DfsphReference(scene);
            DfsphSettings dfsph = scene.Settings.Dfsph;
            for (int step = 0; step < 8; step++)
            {
                reference.Step();
                TestContext.WriteLine($"step {step}: dt {reference.LastTimeStep:G3}, divergence {reference.DivergenceIterations} ({reference.DivergenceError:G3}), " +
                    $"density {reference.DensityIterations} ({reference.DensityError:G3}), compression {MeanCompression(reference, scene.Settings.RestDensity):G3}, " +
                    $"max speed {reference.Velocities.Max(v => v.Length):G3}, penetrations {reference.Penetrations}");
                Assert.That(reference.DensityIterations, Is.LessThan(dfsph.MaxIterations));
                Assert.That(reference.DensityError, Is.LessThanOrEqualTo(dfsph.MaxDensityError));
                Assert.That(reference.DivergenceIterations, Is.LessThan(dfsph.MaxIterations));
                Assert.That(reference.DivergenceError, Is.LessThanOrEqualTo(dfsph.MaxDivergenceError));
            }
        }

        [Test]
        public void TheContactLayerHoldsABlockOffTheFaces()
        {
            // The block on the floor for 0.4 s: without the walls' contact layer the first layer is pressed onto the
            // faces and the clamp catches 492 particles in these 100 steps (Documentation~/methods.md, "Boundaries").
            FluidScene scene = Scene(new Box(Vector3.Zero, new Vector3(6 * Spacing, 12 * Spacing, 6 * Spacing)));
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(6 * Spacing))));
            var reference = new DfsphReference(scene);
            reference.Step(100);
            Assert.That(reference.Penetrations, Is.Zero);
            Assert.That(reference.Velocities.Max(v => v.Length), Is.LessThan(1.0), "no run-away");
        }

        [Test]
        public void AColumnOnTheFloorComesToRest()
        {
            // The block on the floor, viscous enough (50 Pa s) to damp the sloshing that the settling of its free
            // surface starts: with the whole of last step's pressure as the warm start it keeps bouncing on the floor
            // (RMS speed 0.05 m/s after 0.8 s, the pressure cycling from 0 to ten times hydrostatic).
            FluidScene scene = Scene(new Box(Vector3.Zero, new Vector3(6 * Spacing, 12 * Spacing, 6 * Spacing)));
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(6 * Spacing))));
            scene.Settings.Viscosity = 50;
            scene.Settings.TimeStep = 2e-3f;
            var reference = new DfsphReference(scene);
            reference.Step(400);
            double rms = Math.Sqrt(reference.Velocities.Average(v => Double3.Dot(v, v)));
            TestContext.Progress.WriteLine($"after {reference.Count} particles' 0.8 s: RMS speed {rms:G3} m/s, max {reference.Velocities.Max(v => v.Length):G3} m/s, " +
                $"mean compression {MeanCompression(reference, scene.Settings.RestDensity):P3}");
            Assert.That(rms, Is.LessThan(0.01));
            Assert.That(MeanCompression(reference, scene.Settings.RestDensity), Is.LessThanOrEqualTo(1e-3));
        }
    }
}
