using Rill.Sph.Core;
using UnityEditor;
using UnityEngine;

namespace Rill.Sph.Editor
{
    /// <summary>Where emitters add fluid (a disk and its jet, or a box) and where drains take it away.</summary>
    static class FluidEmitterGizmos
    {
        static readonly Color Emitting = new Color(0.2f, 0.9f, 0.5f), Draining = new Color(1f, 0.45f, 0.2f);

        [DrawGizmo(GizmoType.Selected | GizmoType.NonSelected | GizmoType.Pickable)]
        static void Draw(FluidEmitter emitter, GizmoType type)
        {
            Gizmos.matrix = Matrix4x4.identity;
            Gizmos.color = Tint(Emitting, type);
            Vector3 at = emitter.transform.position;
            if (emitter.Shape == EmitterShape.Nozzle)
            {
                // The sphere bounds the disk; the line shows where the jet goes.
                Gizmos.DrawWireSphere(at, emitter.Radius);
                Gizmos.DrawLine(at, at + 4 * Mathf.Max(emitter.Radius, 0.02f) * emitter.transform.forward);
            }
            else
            {
                Gizmos.matrix = AlongTheBox(emitter.transform);
                Gizmos.DrawWireCube(new Vector3(0f, 0f, 0f), emitter.Size);
            }
        }

        [DrawGizmo(GizmoType.Selected | GizmoType.NonSelected | GizmoType.Pickable)]
        static void Draw(FluidDrain drain, GizmoType type)
        {
            Gizmos.matrix = Matrix4x4.identity;
            Gizmos.color = Tint(Draining, type);
            if (drain.Shape == DrainShape.Sphere)
            {
                Gizmos.DrawWireSphere(drain.transform.position, drain.Radius);
            }
            else
            {
                Gizmos.matrix = AlongTheBox(drain.transform);
                Gizmos.DrawWireCube(new Vector3(0f, 0f, 0f), drain.Size);
            }
        }

        // Box volumes are aligned with the simulator's box, which is this object's parent simulator.
        static Matrix4x4 AlongTheBox(Transform t)
        {
            FluidSimulator simulator = t.GetComponentInParent<FluidSimulator>();
            Quaternion rotation = simulator != null ? simulator.transform.rotation : t.rotation;
            return Matrix4x4.TRS(t.position, rotation, Vector3.one);
        }

        static Color Tint(Color c, GizmoType type) => (type & GizmoType.Selected) != 0 ? c : new Color(c.r, c.g, c.b, 0.5f);
    }
}
