using System;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests
{
    public class ReferenceSolverTests
    {
        [Test]
        public void InteriorDensityOfTheLatticeIsNearRest()
        {
            // A 9^3 block; the centre particle has its whole support inside the fluid. With h = 2 s
            // the poly6 sum over a cubic lattice is within 1% of 1 / s^3.
            var scene = new FluidScene { Container = new Box(Vector3.Zero, Vector3.One), Jitter = 0, Settings = FluidSettings.Seed2003() };
            scene.Settings.ParticleSpacing = 0.02f;
            scene.Settings.SmoothingRadius = 0.04f;
            scene.Settings.Gravity = Vector3.Zero;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.18f))));
            var reference = new ReferenceSolver(scene);
            reference.Step();
            int centre = 4 + 9 * (4 + 9 * 4);
            Assert.That(reference.Densities[centre] / scene.Settings.RestDensity, Is.EqualTo(1.0).Within(0.01));
            Assert.That(reference.Densities[0], Is.LessThan(reference.Densities[centre]));
        }

        [Test]
        public void ASingleParticleFallsFreelyAndBounces()
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, Vector3.One), Settings = FluidSettings.Seed2003() };
            scene.Settings.TimeStep = 0.0005f;
            scene.Settings.Restitution = 0.5f;
            scene.Particles.Add(new FluidParticle(new Vector3(0.5f, 0.5f, 0.5f)));
            var reference = new ReferenceSolver(scene);
            reference.Step(200);
            double dt = scene.Settings.TimeStep, g = scene.Settings.Gravity.Y;
            // Symplectic Euler: v_n = n g dt, x_n = x_0 + g dt^2 n (n + 1) / 2.
            Assert.That(reference.Velocities[0].Y, Is.EqualTo(200 * g * dt).Within(1e-9));
            Assert.That(reference.Positions[0].Y, Is.EqualTo(0.5 + g * dt * dt * 200 * 201 / 2).Within(1e-9));

            reference.Step(2000);
            Assert.That(reference.Positions[0].Y, Is.GreaterThanOrEqualTo(0.0));
            Assert.That(reference.Velocities[0].Y, Is.LessThan(Math.Sqrt(2 * 9.81 * 0.5)));
        }

        [Test]
        public void PairForcesAreEqualAndOpposite()
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, Vector3.One), Settings = FluidSettings.Seed2003() };
            scene.Settings.Gravity = Vector3.Zero;
            scene.Particles.Add(new FluidParticle(new Vector3(0.5f, 0.5f, 0.5f), new Vector3(1, 0, 0)));
            scene.Particles.Add(new FluidParticle(new Vector3(0.52f, 0.51f, 0.5f), new Vector3(0, -1, 0)));
            var reference = new ReferenceSolver(scene);
            reference.Step();
            // Momentum changes by m (a_0 + a_1) dt with a = f / rho: equal densities make the forces cancel.
            Double3 sum = reference.Forces[0] + reference.Forces[1];
            Assert.That(sum.Length, Is.LessThan(1e-9 * reference.Forces[0].Length));
            Assert.That(reference.Forces[0].Length, Is.GreaterThan(0));
        }
    }
}
