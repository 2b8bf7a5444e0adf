using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>The Wcsph and Dfsph kernels on each device against their double-precision references.</summary>
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class MethodsVsReferenceTests
    {
        readonly string deviceName;

        public MethodsVsReferenceTests(string device) => deviceName = device;

        IComputeDevice Device => Devices.Named(deviceName);

        // A block against the floor and two walls, so every wall term and the free surface take part.
        static FluidScene Block(PressureMethod method, NeighbourSort sort = NeighbourSort.Counting)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.16f, 0.2f, 0.12f)), Jitter = 0.1f, Seed = 5, Settings = FluidSettings.Water() };
            scene.Settings.Method = method;
            scene.Settings.Sort = sort;
            scene.Settings.ParticleSpacing = 0.02f;
            scene.Settings.SmoothingRadius = 0.04f;
            scene.Settings.Viscosity = 0.5f;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.12f, 0.12f, 0.12f)), new Vector3(0.3f, 0, 0)));
            return scene;
        }

        // A lattice whose first layers sit a tenth of the spacing from the floor and two walls, moving into them:
        // inside the walls' contact layer (ContainerWalls.ContactReach), which the block above never reaches.
        static FluidScene AgainstTheFaces(PressureMethod method)
        {
            FluidScene scene = Block(method);
            scene.Blocks.Clear();
            const float s = 0.02f;
            for (int z = 0; z < 5; z++)
            for (int y = 0; y < 5; y++)
            for (int x = 0; x < 5; x++)
                scene.Particles.Add(new FluidParticle(new Vector3(0.1f + x, 0.1f + y, 0.1f + z) * s, new Vector3(-0.2f, -0.3f, -0.1f)));
            return scene;
        }

        // The block with a still sphere in it and a tilted box sliding and turning through its side.
        internal static FluidScene WithColliders(PressureMethod method)
        {
            FluidScene scene = Block(method);
            scene.Colliders.Add(FluidCollider.Sphere(new Vector3(0.06f, 0.05f, 0.06f), 0.025f));
            scene.Colliders.Add(FluidCollider.Box(new Vector3(0.125f, 0.06f, 0.06f), new Vector3(0.01f, 0.04f, 0.03f),
                Quaternion.CreateFromYawPitchRoll(0.3f, 0.2f, 0.1f)).Moving(new Vector3(-0.4f, 0.1f, 0), new Vector3(0, 3, 1)));
            return scene;
        }

        // The block with a mesh collider in it: a rounded box's field, sampled on a grid, turning as it moves.
        static FluidScene WithAMeshCollider(PressureMethod method)
        {
            FluidScene scene = Block(method);
            SignedDistanceField field = SignedDistanceField.FromFunction(
                p => new Double3(Math.Max(Math.Abs(p.X) - 0.02, 0), Math.Max(Math.Abs(p.Y) - 0.01, 0), Math.Max(Math.Abs(p.Z) - 0.02, 0)).Length - 0.01,
                new Vector3(0.07f, 0.06f, 0.07f), 0.005f);
            scene.Colliders.Add(FluidCollider.Mesh(new Vector3(0.07f, 0.05f, 0.06f), Quaternion.CreateFromYawPitchRoll(0.4f, 0.1f, 0.2f), field)
                .Moving(new Vector3(0.2f, 0, 0.1f), new Vector3(1, 2, 0)));
            return scene;
        }

        static ReferenceParticles Reference(FluidScene scene) => scene.Settings.Method == PressureMethod.Dfsph
            ? new DfsphReference(scene) : (ReferenceParticles)new WcsphReference(scene);

        [Test]
        public void OneStepMatchesTheReference([Values(PressureMethod.Dfsph, PressureMethod.Wcsph)] PressureMethod method,
            [Values] NeighbourSort sort) => MatchesTheReference(Block(method, sort));

        /// <summary>The solves' Chebyshev semi-iteration, from its second round, on both (the defaults' rho and start, or these).</summary>
        [Test]
        public void TheChebyshevSolveMatchesTheReference()
        {
            FluidScene scene = Block(PressureMethod.Dfsph);
            scene.Settings.Dfsph.ChebyshevRho = 0.95f;
            scene.Settings.Dfsph.ChebyshevStart = 1;
            MatchesTheReference(scene);
        }

        [Test]
        public void TheContactLayerMatchesTheReference([Values(PressureMethod.Dfsph, PressureMethod.Wcsph)] PressureMethod method) =>
            MatchesTheReference(AgainstTheFaces(method));

        [Test]
        public void CollidersMatchTheReference([Values(PressureMethod.Dfsph, PressureMethod.Wcsph)] PressureMethod method)
        {
            FluidScene scene = WithColliders(method);
            MatchesTheReference(scene, out FluidCollider[] moved, out ReferenceParticles reference);
            for (int k = 0; k < moved.Length; k++)
            {
                Assert.That((new Double3(moved[k].Center) - new Double3(reference.Colliders[k].Center)).Length, Is.LessThan(1e-6), $"centre of collider {k}");
                Assert.That(Quaternion.Dot(moved[k].Rotation, reference.Colliders[k].Rotation), Is.GreaterThan(1 - 1e-6), $"rotation of collider {k}");
            }
            Assert.That(moved[1].Center, Is.Not.EqualTo(scene.Colliders[1].Center), "the moving box moved");
        }

        [Test]
        public void ColliderImpulsesMatchTheReference()
        {
            FluidScene scene = WithColliders(PressureMethod.Dfsph);
            for (int k = 0; k < scene.Colliders.Count; k++)
                scene.Colliders[k] = scene.Colliders[k].Reporting();
            using var solver = new FluidSolver(Device, scene);
            var reference = new DfsphReference(scene);
            solver.Step(2);
            reference.Step(2);
            var impulses = new Vector3[2];
            var angular = new Vector3[2];
            solver.ReadColliderImpulses(impulses, angular);
            for (int k = 0; k < 2; k++)
            {
                // A sphere's pressure acts through its centre: its angular impulse is zero but for rounding, so it is judged
                // against the impulse times the sphere's radius.
                double scale = reference.ColliderImpulses[k].Length;
                double angularScale = Math.Max(reference.ColliderAngularImpulses[k].Length, scale * scene.Colliders[k].Extents.X);
                double error = (new Double3(impulses[k]) - reference.ColliderImpulses[k]).Length / scale;
                double angularError = (new Double3(angular[k]) - reference.ColliderAngularImpulses[k]).Length / angularScale;
                TestContext.Progress.WriteLine($"collider {k}: impulse {reference.ColliderImpulses[k]} N s, error {error:E2}; angular {reference.ColliderAngularImpulses[k]}, error {angularError:E2}");
                Assert.That(scale, Is.GreaterThan(0), "the water pushes the collider");
                Assert.That(error, Is.LessThan(1e-4), $"impulse of collider {k}");
                Assert.That(angularError, Is.LessThan(1e-4), $"angular impulse of collider {k}");
            }
            solver.ReadColliderImpulses(impulses, angular);
            Assert.That(impulses[0], Is.EqualTo(Vector3.Zero), "a read starts the sums again");
        }

        [Test]
        public void AMeshColliderMatchesTheReference([Values(PressureMethod.Dfsph, PressureMethod.Wcsph)] PressureMethod method)
        {
            FluidScene scene = WithAMeshCollider(method);
            MatchesTheReference(scene, out FluidCollider[] moved, out ReferenceParticles reference);
            Assert.That((new Double3(moved[0].Center) - new Double3(reference.Colliders[0].Center)).Length, Is.LessThan(1e-6));
            Assert.That(moved[0].Field, Is.SameAs(scene.Colliders[0].Field), "ReadColliders gives the field back");
        }

        void MatchesTheReference(FluidScene scene) => MatchesTheReference(scene, out _, out _);

        void MatchesTheReference(FluidScene scene, out FluidCollider[] colliders, out ReferenceParticles reference)
        {
            PressureMethod method = scene.Settings.Method;
            NeighbourSort sort = scene.Settings.Sort;
            using var solver = new FluidSolver(Device, scene);
            reference = Reference(scene);
            for (int step = 0; step < 2; step++)
            {
                solver.Step();
                reference.Step();
                if (reference is DfsphReference dfsph)
                {
                    SolverIterations it = solver.LastIterations;
                    Assert.That(it.Density, Is.EqualTo(dfsph.DensityIterations), $"density iterations, step {step}");
                    Assert.That(it.Divergence, Is.EqualTo(dfsph.DivergenceIterations), $"divergence iterations, step {step}");
                }
            }
            TestScenes.AssertMatchesTheReference(solver.ReadState(), reference, $"{method} {sort}");
            colliders = solver.ReadColliders();
        }

        [Test]
        public void InviscidDfsphAfterMuller2003KeepsNoneOfItsForces()
        {
            FluidScene scene = TestScenes.SettlingBlock();
            using var solver = new FluidSolver(Device, scene);
            solver.Step(5);
            FluidSettings water = FluidSettings.Water();
            water.Viscosity = 0;
            solver.ApplySettings(water);
            solver.Step();
            ParticleState state = solver.ReadState();
            Assert.That(state.Forces.Max(f => f.Length()), Is.Zero, "Dfsph without viscosity has no force pass");
            Assert.That(state.Pressures.Max(), Is.GreaterThan(0), "and holds the fluid by pressure");
        }
    }
}
