using System.Threading;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;

namespace Rill.Sph.Kernels
{
    /// <summary>What the ports need of HLSL that Unity.Mathematics spells differently or lacks.</summary>
    static class Hlsl
    {
        public static float3 xyz(System.Numerics.Vector4 v) => new float3(v.X, v.Y, v.Z);

        /// <summary>firstbitlow of a non-zero mask.</summary>
        public static uint FirstBitLow(uint mask) => (uint)math.tzcnt(mask);

        /// <summary>InterlockedAdd(buffer[index], value, original): the value before the addition.</summary>
        public static unsafe uint InterlockedAdd(NativeArray<uint> buffer, uint index, uint value)
        {
            int* words = (int*)NativeArrayUnsafeUtility.GetUnsafePtr(buffer);
            return unchecked((uint)Interlocked.Add(ref words[index], (int)value) - value);
        }

        /// <summary>InterlockedMax(buffer[index], value) on unsigned words.</summary>
        public static unsafe void InterlockedMax(NativeArray<uint> buffer, uint index, uint value)
        {
            int* words = (int*)NativeArrayUnsafeUtility.GetUnsafePtr(buffer);
            int seen = Volatile.Read(ref words[index]);
            while (unchecked((uint)seen) < value)
            {
                int before = Interlocked.CompareExchange(ref words[index], unchecked((int)value), seen);
                if (before == seen) return;
                seen = before;
            }
        }
    }
}
