// Base URL of the pages below: https://docs.unity3d.com/2022.3/Documentation/ScriptReference/
// The physics module (com.unity.modules.physics).
namespace UnityEngine
{
    // Collider.html
    public class Collider : Component
    {
        public bool enabled { get => throw null; set => throw null; }
        public bool isTrigger { get => throw null; set => throw null; }
    }

    // SphereCollider.html
    public class SphereCollider : Collider
    {
        public Vector3 center { get => throw null; set => throw null; }
        public float radius { get => throw null; set => throw null; }
    }

    // BoxCollider.html
    public class BoxCollider : Collider
    {
        public Vector3 center { get => throw null; set => throw null; }
        public Vector3 size { get => throw null; set => throw null; }
    }

    // CapsuleCollider.html
    public class CapsuleCollider : Collider
    {
        public Vector3 center { get => throw null; set => throw null; }
        public float radius { get => throw null; set => throw null; }
        public float height { get => throw null; set => throw null; }
        public int direction { get => throw null; set => throw null; }
    }

    // MeshCollider.html
    public class MeshCollider : Collider
    {
        public Mesh sharedMesh { get => throw null; set => throw null; }
    }

    // ForceMode.html
    public enum ForceMode
    {
        Force = 0,
        Acceleration = 5,
        Impulse = 1,
        VelocityChange = 2,
    }

    // Rigidbody.html
    public class Rigidbody : Component
    {
        public Vector3 velocity { get => throw null; set => throw null; }
        public Vector3 angularVelocity { get => throw null; set => throw null; }
        public bool isKinematic { get => throw null; set => throw null; }
        public float mass { get => throw null; set => throw null; }
        public void AddForceAtPosition(Vector3 force, Vector3 position, ForceMode mode = ForceMode.Force) => throw null;
        public void AddTorque(Vector3 torque, ForceMode mode = ForceMode.Force) => throw null;
    }
}
