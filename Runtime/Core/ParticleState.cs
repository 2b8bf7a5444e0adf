using System.Numerics;

namespace Rill.Sph.Core
{
    /// <summary>
    /// A copy of every live particle, in the order of their ids. Densities and forces are the ones the
    /// last substep computed, at the positions it started from.
    /// </summary>
    public sealed class ParticleState
    {
        /// <summary>Each entry's particle id, ascending; 0 .. Count - 1 in a scene without emitters and drains.</summary>
        public readonly uint[] Ids;
        public readonly Vector4[] Positions;
        public readonly Vector4[] Velocities;
        public readonly float[] Densities;
        public readonly Vector4[] Forces;
        /// <summary>Pressure (Pa) as the method defines it: k (rho - rho0), Tait, or Dfsph's K rho^2 / rho0.</summary>
        public readonly float[] Pressures;
        /// <summary>Since the start: particles of the fluid body the safety clamp had caught (FluidSolver.ClampCatches).</summary>
        public long Penetrations;
        /// <summary>Since the start: spray particles the clamp had caught, where it is their collision with the wall.</summary>
        public long SprayContacts;
        /// <summary>The part of Penetrations and SprayContacts the clamp found inside colliders (FluidSolver.ColliderCatches).</summary>
        public long ColliderPenetrations, ColliderSprayContacts;

        public ParticleState(int count)
        {
            Ids = new uint[count];
            for (int i = 0; i < count; i++)
                Ids[i] = (uint)i;
            Positions = new Vector4[count];
            Velocities = new Vector4[count];
            Densities = new float[count];
            Forces = new Vector4[count];
            Pressures = new float[count];
        }

        public int Count => Positions.Length;
    }

    /// <summary>What the neighbour search visits for one particle (see Shaders/NeighbourStats.compute).</summary>
    public struct NeighbourCount
    {
        public uint WithinRadius;
        public uint Candidates;
        public uint IdSum;
        public uint IdHashSum;

        /// <summary>The hash the kernel sums, so that a brute-force count can be compared with it.</summary>
        public static uint HashId(uint x)
        {
            unchecked
            {
                x ^= x >> 16;
                x *= 0x7feb352du;
                x ^= x >> 15;
                x *= 0x846ca68bu;
                x ^= x >> 16;
                return x;
            }
        }
    }
}
