using NUnit.Framework;
using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph.Tests
{
    /// <summary>Fluid Obstacles read from Unity's colliders, in the frame of the simulator's box.</summary>
    public class FluidObstacleTests
    {
        GameObject box;

        [TearDown]
        public void DestroyBox()
        {
            if (box != null) Object.DestroyImmediate(box);
        }

        FluidSimulator Simulator()
        {
            box = new GameObject("Fluid box");
            box.SetActive(false);
            box.transform.position = new Vector3(1, 2, 3);
            var simulator = box.AddComponent<FluidSimulator>();
            simulator.BoxSize = new Vector3(0.4f, 0.3f, 0.2f);
            return simulator;
        }

        T Obstacle<T>(Vector3 localPosition, Quaternion localRotation, Vector3 localScale, out FluidObstacle obstacle) where T : Collider
        {
            var child = new GameObject("Obstacle");
            child.transform.SetParent(box.transform, false);
            child.transform.localPosition = localPosition;
            child.transform.localRotation = localRotation;
            child.transform.localScale = localScale;
            T collider = child.AddComponent<T>();
            obstacle = child.AddComponent<FluidObstacle>();
            return collider;
        }

        [Test]
        public void AScaledTurnedBoxColliderIsTheSameBoxInTheBoxFrame()
        {
            FluidSimulator simulator = Simulator();
            var turn = Quaternion.Euler(0, 30, 0);
            BoxCollider collider = Obstacle<BoxCollider>(Vector3.zero, turn, new Vector3(0.5f, 0.5f, 0.5f), out FluidObstacle obstacle);
            collider.size = new Vector3(0.2f, 0.4f, 0.6f);
            Assert.That(obstacle.TryDescribe(simulator, 0, out FluidCollider c), Is.True);
            Assert.That(c.Shape, Is.EqualTo(ColliderShape.Box));
            // At the centre of the box, whose frame starts at its minimum corner.
            Assert.That(c.Center.X, Is.EqualTo(0.2f).Within(1e-5f));
            Assert.That(c.Center.Y, Is.EqualTo(0.15f).Within(1e-5f));
            Assert.That(c.Center.Z, Is.EqualTo(0.1f).Within(1e-5f));
            // The simulator's scale is one, so the child's world matrix has no shear and its lossyScale is exact on every axis.
            Assert.That(c.Extents.X, Is.EqualTo(0.5f * 0.2f * 0.5f).Within(1e-6f));
            Assert.That(c.Extents.Y, Is.EqualTo(0.5f * 0.4f * 0.5f).Within(1e-6f));
            Assert.That(c.Extents.Z, Is.EqualTo(0.5f * 0.6f * 0.5f).Within(1e-6f));
            Assert.That(System.Numerics.Quaternion.Dot(c.Rotation, new System.Numerics.Quaternion(turn.x, turn.y, turn.z, turn.w)), Is.GreaterThan(0.99999f).Or.LessThan(-0.99999f));
            Assert.That(c.ReportsForce, Is.False, "no Rigidbody, no two-way coupling");
        }

        [Test]
        public void ACapsuleAlongXLiesAlongXInTheBoxFrame()
        {
            FluidSimulator simulator = Simulator();
            CapsuleCollider collider = Obstacle<CapsuleCollider>(Vector3.zero, Quaternion.identity, new Vector3(0.4f, 0.3f, 0.2f), out FluidObstacle obstacle);
            collider.direction = 0;
            collider.radius = 0.1f;
            collider.height = 1f;
            Assert.That(obstacle.TryDescribe(simulator, 0, out FluidCollider c), Is.True);
            // Scaled by its transform: height 0.4, radius 0.1 * max(0.3, 0.2).
            Assert.That(c.Extents.X, Is.EqualTo(0.03f).Within(1e-5f));
            Assert.That(c.Extents.Y, Is.EqualTo(0.2f - 0.03f).Within(1e-5f));
            var tip = new Double3(c.Center.X + 0.2, c.Center.Y, c.Center.Z);
            Assert.That(c.SignedDistance(tip).Distance, Is.EqualTo(0).Within(1e-5), "its cap ends where the x axis leaves it");
        }

        [Test]
        public void AMeshColliderWithoutABakedFieldIsNamedAndLeftOut()
        {
            FluidSimulator simulator = Simulator();
            Obstacle<MeshCollider>(Vector3.zero, Quaternion.identity, Vector3.one, out FluidObstacle obstacle);
            UnityEngine.TestTools.LogAssert.Expect(LogType.Warning, new System.Text.RegularExpressions.Regex("field is not baked"));
            Assert.That(obstacle.TryDescribe(simulator, 0, out _), Is.False);
        }

        [Test]
        public void ABakedMeshColliderIsItsMeshsSignedDistance()
        {
            FluidSimulator simulator = Simulator();
            MeshCollider collider = Obstacle<MeshCollider>(Vector3.zero, Quaternion.identity, new Vector3(0.4f, 0.3f, 0.2f), out FluidObstacle obstacle);
            // A closed cube of edge 1 in its own frame, 0.4 x 0.3 x 0.2 m once its transform's scale applies.
            var cube = new Mesh();
            var corners = new System.Collections.Generic.List<Vector3>();
            for (int i = 0; i < 8; i++)
                corners.Add(new Vector3((i & 1) - 0.5f, ((i >> 1) & 1) - 0.5f, ((i >> 2) & 1) - 0.5f));
            cube.SetVertices(corners);
            cube.SetTriangles(new System.Collections.Generic.List<int>
            {
                0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5,
            }, 0);
            collider.sharedMesh = cube;
            var field = ScriptableObject.CreateInstance<FluidMeshField>();
            field.Bake(cube, obstacle.transform.lossyScale, 0.01f, 0.05f);
            obstacle.MeshField = field;
            Assert.That(obstacle.TryDescribe(simulator, 0, out FluidCollider c), Is.True);
            Assert.That(c.Shape, Is.EqualTo(ColliderShape.Mesh));
            var centre = new Double3(c.Center);
            Assert.That(c.SignedDistance(centre).Distance, Is.EqualTo(-0.1).Within(0.005), "the thinnest half size is 0.1 m");
            Assert.That(c.SignedDistance(centre + new Double3(0.25, 0, 0)).Distance, Is.EqualTo(0.05).Within(0.005));
            Object.DestroyImmediate(field);
            Object.DestroyImmediate(cube);
        }

        [Test]
        public void AnObstacleBelongsToItsNamedSimulatorElseItsParentElseEveryOne()
        {
            FluidSimulator simulator = Simulator();
            var other = new GameObject("Other box").AddComponent<FluidSimulator>();
            var loose = new GameObject("Loose obstacle");
            Obstacle<SphereCollider>(Vector3.zero, Quaternion.identity, Vector3.one, out FluidObstacle inBox);
            try
            {
                loose.AddComponent<SphereCollider>();
                FluidObstacle free = loose.AddComponent<FluidObstacle>();
                Assert.That(free.Belongs(simulator) && free.Belongs(other), Is.True, "nobody's child: every simulator's");
                Assert.That(inBox.Belongs(simulator) && !inBox.Belongs(other), Is.True, "a child: its parent's");
                free.Simulator = other;
                Assert.That(free.Belongs(other) && !free.Belongs(simulator), Is.True, "named: that one only");
                Assert.That(FluidObstacle.Enabled, Has.Member(free), "enabled obstacles are registered");
                loose.SetActive(false);
                Assert.That(FluidObstacle.Enabled, Has.No.Member(free), "and disabled ones leave");
            }
            finally
            {
                Object.DestroyImmediate(loose);
                Object.DestroyImmediate(other.gameObject);
            }
        }

        [Test]
        public void TheBurstBackendRunsObstacles()
        {
            FluidSimulator simulator = Simulator();
            simulator.Backend = FluidBackend.Burst;
            Obstacle<SphereCollider>(new Vector3(0.3f, -0.3f, 0), Quaternion.identity, Vector3.one, out _).radius = 0.1f;
            box.SetActive(true);
            Assert.That(simulator.IsRunning, Is.True);
            Assert.That(simulator.Problems, Is.Empty);
            Assert.That(simulator.BackendName, Does.StartWith("Burst"));
        }
    }
}
