using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>Colliders on both devices: held by pressure, not by the clamp; moved along; paid for only when present.</summary>
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class CollidersTests
    {
        readonly string deviceName;

        public CollidersTests(string deviceName) => this.deviceName = deviceName;

        IComputeDevice Device => Devices.Named(deviceName);

        // Water falling 5 cm onto a sphere that rests on the floor of a small tank. At the default Courant number
        // of 0.25 a substep moves the fastest particle s/2, across the contact layer (s/4), and the container's own
        // floor lets particles through to the clamp (Documentation~/methods.md, "Open problems"); at 0.1 it holds.
        static FluidScene DropOnASphere(params FluidCollider[] colliders)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.16f, 0.24f, 0.16f)), Settings = FluidSettings.Water() };
            scene.Settings.ParticleSpacing = 0.01f;
            scene.Settings.SmoothingRadius = 0.02f;
            scene.Settings.Viscosity = 0.05f;
            scene.Settings.CourantNumber = 0.1f;
            scene.Blocks.Add(new FluidBlock(new Box(new Vector3(0.03f, 0.1f, 0.03f), new Vector3(0.13f, 0.16f, 0.13f))));
            scene.Colliders.AddRange(colliders);
            return scene;
        }

        static readonly FluidCollider Ball = FluidCollider.Sphere(new Vector3(0.08f, 0.05f, 0.08f), 0.04f);

        [Test]
        public void WaterFallingOnASphereIsHeldByPressure()
        {
            FluidScene scene = DropOnASphere(Ball);
            using var solver = new FluidSolver(Device, scene);
            double inside = 0, nearest = double.MaxValue;
            while (solver.SimulatedTime < 0.25)
            {
                solver.Step(10);
                ParticleState state = solver.ReadState();
                inside = Math.Max(inside, state.Positions.Count(p => Ball.SignedDistance(new Double3(p)).Distance < 0));
                nearest = Math.Min(nearest, state.Positions.Min(p => Ball.SignedDistance(new Double3(p)).Distance));
            }
            var (penetrations, spray) = solver.ClampCatches;
            TestContext.Progress.WriteLine($"{solver.ParticleCount} particles, {solver.StepCount} substeps: {penetrations} penetrations, {spray} spray contacts, " +
                $"{solver.ColliderCatches} (body, spray) caught inside the sphere, {inside} inside at a sample; nearest {nearest / scene.Settings.ParticleSpacing:F2} s from it");
            Assert.That(solver.ColliderCatches.penetrations, Is.Zero, "particles of the fluid body the clamp found inside the sphere");
            Assert.That(penetrations, Is.Zero, "particles of the fluid body the clamp caught");
            Assert.That(inside, Is.Zero, "particles inside the sphere when sampled");
        }

        [Test]
        public void APaddlePushesTheWaterAhead()
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.3f, 0.12f, 0.08f)), Settings = FluidSettings.Water() };
            scene.Settings.ParticleSpacing = 0.01f;
            scene.Settings.SmoothingRadius = 0.02f;
            scene.Settings.CourantNumber = 0.1f;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.3f, 0.06f, 0.08f))));
            var paddle = FluidCollider.Box(new Vector3(0.05f, 0.06f, 0.04f), new Vector3(0.01f, 0.05f, 0.03f)).Moving(new Vector3(0.5f, 0, 0));
            scene.Colliders.Add(paddle);
            using var solver = new FluidSolver(Device, scene);
            while (solver.SimulatedTime < 0.2)
                solver.Step(10);

            FluidCollider moved = solver.ReadColliders()[0];
            double travelled = moved.Center.X - paddle.Center.X;
            Assert.That(travelled, Is.EqualTo(0.5 * solver.SimulatedTime).Within(1e-4), "the GPU carried the paddle at its velocity");

            ParticleState state = solver.ReadState();
            double momentum = state.Velocities.Sum(v => (double)v.X) * scene.Settings.ParticleMass;
            int inside = state.Positions.Count(p => moved.SignedDistance(new Double3(p)).Distance < 0);
            var (penetrations, _) = solver.ClampCatches;
            TestContext.Progress.WriteLine($"paddle moved {travelled:F3} m; fluid momentum {momentum:E3} kg m/s; {penetrations} penetrations, " +
                $"{solver.ColliderCatches} (body, spray) caught inside the paddle, {inside} inside at the end");
            Assert.That(momentum, Is.GreaterThan(0.05 * scene.Settings.ParticleMass * solver.ParticleCount * 0.5), "the water moves ahead of the paddle");
            Assert.That(inside, Is.Zero);
            Assert.That(solver.ColliderCatches.penetrations, Is.Zero, "particles of the fluid body the clamp found inside the paddle");
            Assert.That(penetrations, Is.Zero);
        }

        [Test]
        public void ThePistonsImpulseIsTheMomentumItGivesTheWater()
        {
            // No gravity, a tube along x: the only force along x on the water is the piston's.
            var (momentum, impulse, catches, particles, _) = Rill.Sph.Host.Validation.ColliderCases.Piston(Device, Rill.Sph.Host.Validation.CaseSize.Small);
            TestContext.Progress.WriteLine($"piston impulse {impulse:E4} N s, water momentum {momentum:E4} kg m/s, {catches} clamp catches");
            Assert.That(catches, Is.Zero, "no clamp changed the momentum");
            double mass = 1000 * 1e-6 * particles;   // rho0 s^3 each, s = 1 cm at the small size
            Assert.That(momentum / mass, Is.GreaterThan(0.05), "the piston moved the water at a tenth of its speed or more");
            Assert.That(momentum, Is.EqualTo(-impulse).Within(0.05 * momentum), "the water's momentum is the reaction to the piston's impulse");
        }

        [Test]
        public void SetCollidersRefusesABadOneByName()
        {
            using var solver = new FluidSolver(Device, DropOnASphere());
            var bad = new[] { Ball, FluidCollider.Capsule(Vector3.One, 0, 0.1f, Quaternion.Identity) };
            var e = Assert.Throws<FluidSettingsException>(() => solver.SetColliders(bad));
            Assert.That(e.Problems.Select(p => p.Parameter), Is.EqualTo(new[] { "colliders[1].Radius" }));
            Assert.That(solver.ColliderCount, Is.Zero, "nothing was taken");

            solver.SetColliders(new[] { Ball, Ball.Moving(Vector3.UnitX) });
            Assert.That(solver.ColliderCount, Is.EqualTo(2));
            Assert.That(solver.ReadColliders()[1].Velocity, Is.EqualTo(Vector3.UnitX));
        }

        [Test]
        public void StillCollidersCostNoPassAndMovingOnesOne()
        {
            int Moves(params FluidCollider[] colliders)
            {
                var device = new CountingDevice(Device);
                using var solver = new FluidSolver(device, DropOnASphere(colliders));
                device.Dispatches.Clear();
                solver.Step(3);
                return device.Dispatches.Where(d => d.Key.StartsWith("Integrate.MoveColliders")).Sum(d => d.Value);
            }
            Assert.That(Moves(), Is.Zero);
            Assert.That(Moves(Ball), Is.Zero);
            Assert.That(Moves(Ball, Ball.Moving(new Vector3(0, 0.1f, 0))), Is.EqualTo(3));
        }
    }
}
