using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests
{
    public class WcsphReferenceTests
    {
        // A 1 m box around a cluster at its centre: no wall is within h of any particle.
        static FluidScene OpenScene()
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, Vector3.One), Settings = FluidSettings.Water() };
            scene.Settings.Method = PressureMethod.Wcsph;
            scene.Settings.Gravity = Vector3.Zero;
            return scene;
        }

        // 27 particles on a 3 x 3 x 3 lattice at 0.8 spacings, each moved and set moving by its own
        // deterministic offset: compressed (so pressure acts), unequal densities, no symmetry.
        static void AddCompressedCluster(FluidScene scene)
        {
            float s = scene.Settings.ParticleSpacing;
            int k = 0;
            for (int z = 0; z < 3; z++)
            for (int y = 0; y < 3; y++)
            for (int x = 0; x < 3; x++, k++)
            {
                var wobble = new Vector3(MathF.Sin(1.3f * k), MathF.Cos(2.1f * k), MathF.Sin(0.7f * k + 1));
                var position = new Vector3(0.5f) + (new Vector3(x, y, z) - Vector3.One) * (0.8f * s) + 0.1f * s * wobble;
                scene.Particles.Add(new FluidParticle(position, 0.3f * new Vector3(wobble.Z, wobble.X, wobble.Y)));
            }
        }

        static Double3 Momentum(ReferenceParticles r)
        {
            Double3 sum = Double3.Zero;
            foreach (Double3 v in r.Velocities) sum += v;
            return sum;
        }

        [Test]
        public void AClusterKeepsItsMomentum()
        {
            // The symmetric pressure term cancels pair by pair (Becker & Teschner 2007, eq. 6). Morris
            // viscosity weighs i by m / rho_j and j by m / rho_i, so it cancels only for equal densities: off here.
            FluidScene scene = OpenScene();
            scene.Settings.Viscosity = 0;
            AddCompressedCluster(scene);
            var reference = new WcsphReference(scene);
            Double3 before = Momentum(reference);
            reference.Step();
            Assert.That(reference.Pressures.Max(), Is.GreaterThan(0));
            reference.Step(2);
            Double3 change = Momentum(reference) - before;
            double scale = reference.Velocities.Max(v => v.Length);
            Assert.That(scale, Is.GreaterThan(1), "the pressure moves the particles");
            Assert.That(change.Length, Is.LessThan(1e-12 * reference.Count * scale));
        }

        [Test]
        public void APairKeepsItsMomentumUnderViscosity()
        {
            // Two particles have equal densities, so the viscous forces are equal and opposite.
            FluidScene scene = OpenScene();
            scene.Settings.Viscosity = 0.5f;
            scene.Particles.Add(new FluidParticle(new Vector3(0.5f, 0.5f, 0.5f), new Vector3(1, 0, 0)));
            scene.Particles.Add(new FluidParticle(new Vector3(0.52f, 0.51f, 0.5f), new Vector3(0, -1, 0)));
            var reference = new WcsphReference(scene);
            reference.Step();
            Assert.That(reference.Forces[0].Length, Is.GreaterThan(0));
            Assert.That((reference.Forces[0] + reference.Forces[1]).Length, Is.LessThan(1e-12 * reference.Forces[0].Length));
            Assert.That((Momentum(reference) - new Double3(1, -1, 0)).Length, Is.LessThan(1e-12));
            // Viscosity slows the approach along the line of centres.
            Assert.That(ApproachSpeed(reference.Positions[0] - reference.Positions[1], reference.Velocities[0] - reference.Velocities[1]),
                Is.LessThan(ApproachSpeed(new Double3(scene.Particles[0].Position) - new Double3(scene.Particles[1].Position), new Double3(1, 1, 0))));
        }

        static double ApproachSpeed(Double3 xij, Double3 vij) => -Double3.Dot(xij, vij) / xij.Length;

        [Test]
        public void PressureIsNeverNegative()
        {
            // A block at rest density has its free surface and its corners below rho0: the Tait equation
            // would pull there, the clamp keeps p >= 0.
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.2f, 0.2f, 0.2f)), Jitter = 0.2f, Settings = FluidSettings.Water() };
            scene.Settings.Method = PressureMethod.Wcsph;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.1f, 0.1f, 0.1f))));
            var reference = new WcsphReference(scene);
            for (int step = 0; step < 5; step++)
            {
                reference.Step();
                Assert.That(reference.Densities.Min(), Is.LessThan(0.9 * scene.Settings.RestDensity));
                Assert.That(reference.Pressures.Max(), Is.GreaterThan(0));
                Assert.That(reference.Pressures.Min(), Is.GreaterThanOrEqualTo(0.0));
            }
        }

        [Test]
        public void ALoneParticleStepsByTheSoundSpeedLimit()
        {
            // No neighbours and no walls: no pressure, a = g, and the adaptive step is lambda h / (c + |v|),
            // the smallest of the limits for c = 30 m/s (the acceleration limit is 0.016 s, TimeStep 0.004 s).
            var scene = new FluidScene { Container = new Box(Vector3.Zero, Vector3.One), Settings = FluidSettings.Water() };
            scene.Settings.Method = PressureMethod.Wcsph;
            scene.Particles.Add(new FluidParticle(new Vector3(0.5f, 0.9f, 0.5f)));
            var reference = new WcsphReference(scene);
            double lambda = scene.Settings.CourantNumber, h = scene.Settings.SmoothingRadius, c = scene.Settings.Wcsph.SoundSpeed;
            double g = scene.Settings.Gravity.Y, v = 0, y = reference.Positions[0].Y;
            for (int step = 0; step < 50; step++)
            {
                double dt = lambda * h / (c + Math.Abs(v));
                v += g * dt;
                y += v * dt;
                reference.Step();
                Assert.That(reference.LastTimeStep, Is.EqualTo(dt).Within(1e-15));
            }
            Assert.That(reference.Velocities[0].Y, Is.EqualTo(v).Within(1e-12));
            Assert.That(reference.Positions[0].Y, Is.EqualTo(y).Within(1e-12));
            Assert.That(reference.Pressures[0], Is.EqualTo(0.0));
            Assert.That(reference.Forces[0].Length, Is.EqualTo(0.0));
        }
    }
}
