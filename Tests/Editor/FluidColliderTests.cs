using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests
{
    public class FluidColliderTests
    {
        const double H = 0.04, Offset = 0.003, Reach = 0.005;

        static readonly Quaternion Tilt = Quaternion.Normalize(Quaternion.CreateFromYawPitchRoll(0.4f, -0.7f, 0.25f));

        static IEnumerable<FluidCollider> Shapes()
        {
            yield return FluidCollider.Sphere(new Vector3(0.1f, 0.2f, 0.3f), 0.05f);
            yield return FluidCollider.Box(new Vector3(0.1f, 0.2f, 0.3f), new Vector3(0.08f, 0.02f, 0.05f), Tilt);
            yield return FluidCollider.Capsule(new Vector3(0.1f, 0.2f, 0.3f), 0.03f, 0.06f, Tilt);
        }

        [Test]
        public void TheNormalIsTheGradientOfTheDistance([ValueSource(nameof(Shapes))] FluidCollider c)
        {
            var random = new Random(3);
            const double e = 1e-6;
            for (int n = 0; n < 200; n++)
            {
                var x = new Double3(c.Center.X + 0.3 * (random.NextDouble() - 0.5), c.Center.Y + 0.3 * (random.NextDouble() - 0.5),
                    c.Center.Z + 0.3 * (random.NextDouble() - 0.5));
                var (_, normal) = c.SignedDistance(x);
                var gradient = new Double3(
                    (c.SignedDistance(x + new Double3(e, 0, 0)).Distance - c.SignedDistance(x - new Double3(e, 0, 0)).Distance) / (2 * e),
                    (c.SignedDistance(x + new Double3(0, e, 0)).Distance - c.SignedDistance(x - new Double3(0, e, 0)).Distance) / (2 * e),
                    (c.SignedDistance(x + new Double3(0, 0, e)).Distance - c.SignedDistance(x - new Double3(0, 0, e)).Distance) / (2 * e));
                // Where two faces of a box are equally near inside, the gradient jumps: skip those few points.
                if (Math.Abs(gradient.Length - 1) > 1e-3) continue;
                Assert.That((gradient - normal).Length, Is.LessThan(1e-4), $"{c.Shape} at {x}");
                Assert.That(normal.Length, Is.EqualTo(1).Within(1e-6), "a unit normal, up to the float rotation");
            }
        }

        [Test]
        public void TheDistanceIsZeroOnTheSurfaceAndNegativeInside()
        {
            FluidCollider sphere = Shapes().First(), box = Shapes().Skip(1).First(), capsule = Shapes().Last();
            var centre = new Double3(sphere.Center);
            Assert.That(sphere.SignedDistance(centre + new Double3(0, 0.05, 0)).Distance, Is.EqualTo(0).Within(1e-7));
            Assert.That(sphere.SignedDistance(centre).Distance, Is.EqualTo(-0.05).Within(1e-7));

            // The tilted box's local +x face, half a size along its rotated x axis.
            Double3 localX = new Double3(Vector3.Transform(Vector3.UnitX, Tilt));
            Assert.That(box.SignedDistance(centre + 0.08 * localX).Distance, Is.EqualTo(0).Within(1e-6));
            Assert.That(box.SignedDistance(centre + 0.1 * localX).Distance, Is.EqualTo(0.02).Within(1e-6));
            Assert.That(box.SignedDistance(centre).Distance, Is.EqualTo(-0.02).Within(1e-6), "the nearest face is the thinnest");

            // The capsule's cap: radius beyond the end of its tilted axis.
            Double3 localY = new Double3(Vector3.Transform(Vector3.UnitY, Tilt));
            Assert.That(capsule.SignedDistance(centre + (0.06 + 0.03) * localY).Distance, Is.EqualTo(0).Within(1e-6));
            Assert.That(capsule.SignedDistance(centre + 0.05 * localY).Distance, Is.EqualTo(-0.03).Within(1e-6));
        }

        [Test]
        public void AFaceOfALargeBoxIsAContainerWall()
        {
            // A box filling x < 1/8 of a container [0, 1]^3: near that face it is the wall x = 1/8 of a container [1/8, 1]^3.
            var scene = new[] { FluidCollider.Box(new Vector3(-0.875f, 0.5f, 0.5f), new Vector3(1f, 2f, 2f)) };
            var container = new Box(Vector3.Zero, Vector3.One);
            var wall = new Box(new Vector3(0.125f, 0, 0), Vector3.One);
            foreach (double x in new[] { 0.125, 0.126, 0.13, 0.145, 0.164, 0.2 })
            {
                var p = new Double3(x, 0.5, 0.5);
                var b = Boundaries.Sample(p, container, scene, H, Offset, Reach);
                var (volume, gradient) = ContainerWalls.Sample(p, wall, H, Offset, Reach);
                Assert.That(b.VolumeFraction, Is.EqualTo(volume).Within(1e-6), $"volume at x = {x}");
                Assert.That((b.Gradient - gradient).Length, Is.LessThan(1e-6 * Math.Max(1, gradient.Length)), $"gradient at x = {x}");
                Assert.That(b.Flux, Is.EqualTo(0), "a collider at rest");
            }
        }

        [Test]
        public void AMovingColliderBringsItsVelocityAlongTheGradient()
        {
            var container = new Box(new Vector3(-1), new Vector3(1));
            var v = new Vector3(0.3f, -0.2f, 0.5f);
            FluidCollider ball = FluidCollider.Sphere(Vector3.Zero, 0.1f).Moving(v);
            var p = new Double3(0.11, 0.02, -0.01);
            var b = Boundaries.Sample(p, container, new[] { ball }, H, Offset, Reach);
            Assert.That(b.Gradient.Length, Is.GreaterThan(0));
            Assert.That(b.Flux, Is.EqualTo(Double3.Dot(new Double3(v), b.Gradient)).Within(1e-9 * b.Gradient.Length));

            // Spinning about its centre a sphere's surface moves along it, never into the fluid: no flux.
            FluidCollider spinning = FluidCollider.Sphere(Vector3.Zero, 0.1f).Moving(Vector3.Zero, new Vector3(0, 20, 0));
            var s = Boundaries.Sample(p, container, new[] { spinning }, H, Offset, Reach);
            Assert.That(s.Flux, Is.EqualTo(0).Within(1e-9 * s.Gradient.Length));
        }

        [Test]
        public void TheSafetyNetPutsAParticleBackOnTheSurface([ValueSource(nameof(Shapes))] FluidCollider c)
        {
            var x = new Double3(c.Center) + new Double3(0.001, 0.002, -0.001);
            var v = new Double3(0, -1, 0);
            Assert.That(Boundaries.Collide(ref x, ref v, new[] { c }, 0.3), Is.True);
            Assert.That(c.SignedDistance(x).Distance, Is.EqualTo(0).Within(1e-6));
            Assert.That(Double3.Dot(v, c.SignedDistance(x).Normal), Is.GreaterThanOrEqualTo(-1e-9), "no speed into the surface");
            Assert.That(Boundaries.Collide(ref x, ref v, new[] { c }, 0.3), Is.False, "outside now");
        }

        [Test]
        public void ARotatingColliderTurnsAtItsAngularVelocity()
        {
            FluidCollider c = FluidCollider.Box(Vector3.Zero, new Vector3(0.1f, 0.01f, 0.05f)).Moving(new Vector3(1, 0, 0), new Vector3(0, 2, 0));
            for (int step = 0; step < 1000; step++)
                c = c.Advanced(0.001);
            Assert.That(c.Center.X, Is.EqualTo(1).Within(1e-4));
            // After 2 rad about y, the local x axis points at (cos 2, 0, -sin 2).
            Vector3 axis = Vector3.Transform(Vector3.UnitX, c.Rotation);
            Assert.That(axis.X, Is.EqualTo(Math.Cos(2)).Within(1e-3));
            Assert.That(axis.Z, Is.EqualTo(-Math.Sin(2)).Within(1e-3));
        }

        [Test]
        public void ABlockLeavesOutThePointsInsideACollider()
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.4f)), Jitter = 0 };
            scene.Settings.ParticleSpacing = 0.02f;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.2f))));
            long full = ParticleLattice.Count(scene);
            scene.Colliders.Add(FluidCollider.Sphere(new Vector3(0.1f), 0.05f));
            List<FluidParticle> particles = ParticleLattice.Fill(scene);
            Assert.That(particles.Count, Is.EqualTo(ParticleLattice.Count(scene)));
            Assert.That(particles.Count, Is.LessThan(full));
            foreach (FluidParticle p in particles)
                Assert.That(scene.Colliders[0].SignedDistance(new Double3(p.Position)).Distance, Is.GreaterThanOrEqualTo(0.01 - 1e-6));
            // A sphere of radius 0.05 plus the half spacing takes about 4/3 pi 0.06^3 / 0.02^3 = 113 points.
            Assert.That(full - particles.Count, Is.InRange(90, 140));
        }

        [Test]
        public void ABadColliderIsRefusedByName()
        {
            var scene = new FluidScene();
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.2f))));
            scene.Colliders.Add(FluidCollider.Sphere(new Vector3(0.5f), -0.1f));
            scene.Colliders.Add(FluidCollider.Box(new Vector3(0.5f), new Vector3(0.1f, 0, 0.1f)));
            FluidCollider turned = FluidCollider.Capsule(new Vector3(0.5f), 0.1f, 0.1f, Quaternion.Identity);
            turned.Rotation = new Quaternion(1, 1, 0, 0);
            scene.Colliders.Add(turned);
            scene.Colliders.Add(FluidCollider.Sphere(new Vector3(float.NaN), 0.1f));
            var problems = scene.Validate().Select(p => p.Parameter).ToList();
            Assert.That(problems, Does.Contain("Colliders[0].Radius"));
            Assert.That(problems, Does.Contain("Colliders[1].HalfSize"));
            Assert.That(problems, Does.Contain("Colliders[2].Rotation"));
            Assert.That(problems, Does.Contain("Colliders[3]"));
            Assert.That(FluidCollider.Sphere(Vector3.Zero, 0.1f).IsValid, Is.True);
            Assert.That(scene.Colliders[0].IsValid, Is.False);
        }

        [Test]
        public void AParticlePlacedInsideAColliderIsRefused()
        {
            var scene = new FluidScene();
            scene.Particles.Add(new FluidParticle(new Vector3(0.5f)));
            scene.Colliders.Add(FluidCollider.Sphere(new Vector3(0.5f), 0.1f));
            Assert.That(scene.Validate().Select(p => p.Parameter), Does.Contain("Particles[0]"));
        }

        // An icosahedron subdivided twice and pushed onto the sphere: 320 triangles.
        static (List<Vector3> vertices, List<int> triangles) Icosphere(float radius)
        {
            float t = (1 + MathF.Sqrt(5)) / 2;
            var v = new List<Vector3>
            {
                new Vector3(-1, t, 0), new Vector3(1, t, 0), new Vector3(-1, -t, 0), new Vector3(1, -t, 0),
                new Vector3(0, -1, t), new Vector3(0, 1, t), new Vector3(0, -1, -t), new Vector3(0, 1, -t),
                new Vector3(t, 0, -1), new Vector3(t, 0, 1), new Vector3(-t, 0, -1), new Vector3(-t, 0, 1),
            };
            var f = new List<int> { 0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1 };
            for (int level = 0; level < 2; level++)
            {
                var next = new List<int>();
                var middle = new Dictionary<(int, int), int>();
                int Middle(int a, int b)
                {
                    var key = a < b ? (a, b) : (b, a);
                    if (!middle.TryGetValue(key, out int m))
                    {
                        m = v.Count;
                        v.Add(0.5f * (v[a] + v[b]));
                        middle[key] = m;
                    }
                    return m;
                }
                for (int k = 0; k < f.Count; k += 3)
                {
                    int a = f[k], b = f[k + 1], c = f[k + 2], ab = Middle(a, b), bc = Middle(b, c), ca = Middle(c, a);
                    next.AddRange(new[] { a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca });
                }
                f = next;
            }
            for (int i = 0; i < v.Count; i++)
                v[i] = radius * Vector3.Normalize(v[i]);
            return (v, f);
        }

        [Test]
        public void AFieldBakedFromAMeshIsItsSignedDistance()
        {
            var (vertices, triangles) = Icosphere(0.05f);
            var moved = vertices.Select(v => v + new Vector3(1, 2, 3)).ToList();
            SignedDistanceField field = SignedDistanceField.FromMesh(moved, triangles, 0.03f, 0.004f, out Vector3 centre);
            Assert.That(Vector3.Distance(centre, new Vector3(1, 2, 3)), Is.LessThan(1e-5f), "the field is centred on the mesh's bounds");
            var ball = FluidCollider.Mesh(Vector3.Zero, Quaternion.Identity, field);
            var random = new Random(7);
            for (int n = 0; n < 300; n++)
            {
                var p = new Double3(0.16 * (random.NextDouble() - 0.5), 0.16 * (random.NextDouble() - 0.5), 0.16 * (random.NextDouble() - 0.5));
                double r = p.Length;
                var (d, normal) = ball.SignedDistance(p);
                // The 320 flat triangles sit up to 1.2 mm inside the sphere; trilinear sampling adds under a cell's worth.
                Assert.That(d, Is.EqualTo(r - 0.05).Within(0.0025), $"at {p}");
                if (Math.Abs(r - 0.05) < 0.02 && r > 0.01)
                    Assert.That(Double3.Dot(normal, p / r), Is.GreaterThan(0.95), $"normal at {p}");
            }
        }

        [Test]
        public void AMeshColliderWithoutAFieldIsRefused()
        {
            var scene = new FluidScene();
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.2f))));
            scene.Colliders.Add(FluidCollider.Mesh(new Vector3(0.5f), Quaternion.Identity, null));
            Assert.That(scene.Validate().Select(p => p.Parameter), Does.Contain("Colliders[0].Field"));
        }

        [Test]
        public void AMeshWoundEitherWayBakesTheSameField()
        {
            var corners = new List<Vector3>();
            for (int i = 0; i < 8; i++)
                corners.Add(new Vector3((i & 1) - 0.5f, ((i >> 1) & 1) - 0.5f, ((i >> 2) & 1) - 0.5f) * 0.2f);
            var outward = new List<int> { 0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5 };
            var inward = new List<int>();
            for (int k = 0; k < outward.Count; k += 3)
                inward.AddRange(new[] { outward[k], outward[k + 2], outward[k + 1] });
            foreach (List<int> triangles in new[] { outward, inward })
            {
                SignedDistanceField field = SignedDistanceField.FromMesh(corners, triangles, 0.04f, 0.01f, out _);
                Assert.That(field.Sample(Double3.Zero).Distance, Is.EqualTo(-0.1).Within(1e-6), "the centre, a half size inside");
                Assert.That(field.Sample(new Double3(0.13, 0, 0)).Distance, Is.EqualTo(0.03).Within(1e-6), "3 cm off a face");
            }
        }
    }
}
