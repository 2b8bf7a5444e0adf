using System;
using System.Collections.Generic;

namespace Rill.Sph.Core
{
    /// <summary>
    /// Sorts (key, index) pairs on the GPU with Batcher's bitonic network (Batcher 1968), padded to
    /// a power of two: SortKeys and SortIndices hold PaddedCount(n) entries, those past n with
    /// key 0xFFFFFFFF. Ties sort by index, so the result equals a sort by (key, index).
    /// </summary>
    public sealed class PairSorter
    {
        readonly IComputeShader shader;
        readonly int sortKernel;
        readonly int groupSize;

        public PairSorter(IComputeShader neighbourGrid)
        {
            shader = neighbourGrid;
            sortKernel = shader.FindKernel("SortPairs");
            groupSize = shader.GetThreadGroupSizeX(sortKernel);
        }

        public static int PaddedCount(int count)
        {
            int n = 1;
            while (n < count) n <<= 1;
            return n;
        }

        /// <summary>
        /// The passes of the network for n padded elements: for each merged block size 2, 4 .. n,
        /// compare-exchange strides block/2 .. 1. That is log2(n) (log2(n) + 1) / 2 passes.
        /// </summary>
        public static IEnumerable<(int block, int stride)> Passes(int paddedCount)
        {
            for (int block = 2; block <= paddedCount; block <<= 1)
                for (int stride = block >> 1; stride > 0; stride >>= 1)
                    yield return (block, stride);
        }

        public void Bind(IComputeBuffer keys, IComputeBuffer indices, IComputeBuffer constants)
        {
            shader.SetBuffer(sortKernel, "SortKeys", keys);
            shader.SetBuffer(sortKernel, "SortIndices", indices);
            shader.SetConstantBuffer("FluidConstants", constants);
        }

        /// <summary>Dispatches every pass; the constants' SortCount must equal paddedCount.</summary>
        public void Sort(int paddedCount)
        {
            int groups = Math.Max(1, (paddedCount / 2 + groupSize - 1) / groupSize);
            foreach (var (block, stride) in Passes(paddedCount))
            {
                shader.SetInt("SortBlock", block);
                shader.SetInt("SortStride", stride);
                shader.Dispatch(sortKernel, groups, 1, 1);
            }
        }
    }
}
