using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph
{
    /// <summary>
    /// Removes every particle of the FluidSimulator this GameObject is a child of that enters a box or a sphere
    /// at this position. The simulator collects its drains when it starts (and on Restart).
    /// </summary>
    [AddComponentMenu("Rill/Fluid Drain")]
    public sealed class FluidDrain : MonoBehaviour
    {
        [Tooltip("Box: aligned with the simulator's box. Sphere: a ball of Radius.")]
        [SerializeField] DrainShape shape = DrainShape.Box;

        [Tooltip("Box: the edges in metres, along the simulator's box axes.")]
        [SerializeField] Vector3 size = new Vector3(0.1f, 0.1f, 0.1f);

        [Tooltip("Sphere: the radius in metres.")]
        [SerializeField, Min(0f)] float radius = 0.05f;

        public DrainShape Shape => shape;
        public Vector3 Size => size;
        public float Radius => radius;

        /// <summary>This drain in the frame of the simulator's box (origin at its minimum corner).</summary>
        public Drain InBoxOf(FluidSimulator simulator)
        {
            Vector3 c = Quaternion.Inverse(simulator.transform.rotation) * (transform.position - simulator.transform.position) + 0.5f * simulator.BoxSize;
            var centre = new System.Numerics.Vector3(c.x, c.y, c.z);
            return shape == DrainShape.Sphere ? Drain.Sphere(centre, radius) : Drain.Box(centre, new System.Numerics.Vector3(size.x, size.y, size.z));
        }
    }
}
