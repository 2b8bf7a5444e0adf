using System;
using System.Collections.Generic;
using System.Linq;
using Rill.Sph.Kernels;

namespace Rill.Sph
{
    /// <summary>
    /// The CPU ports of Runtime/Shaders, by .compute file name and #pragma kernel name, with each kernel's
    /// numthreads.x. A shader or kernel that is not here fails at LoadShader or FindKernel, naming it.
    /// </summary>
    public static class BurstKernels
    {
        static readonly Dictionary<string, BurstKernel[]> shaders = new Dictionary<string, BurstKernel[]>
        {
            ["Frame"] = new[]
            {
                BurstKernel.PerThread<BeginFrame>("BeginFrame", 1),
                BurstKernel.PerThread<CommitCount>("CommitCount", 1),
                BurstKernel.PerThread<CommitSortedCount>("CommitSortedCount", 1),
                BurstKernel.PerThread<EndSubstep>("EndSubstep", 1),
                BurstKernel.PerThread<OpenArguments>("OpenArguments", 1),
                BurstKernel.PerThread<WriteDrawArguments>("WriteDrawArguments", 1),
            },
        };

        /// <summary>Every ported kernel: (shader, kernel, numthreads.x).</summary>
        public static IEnumerable<(string shader, string kernel, int threads)> All
            => shaders.SelectMany(s => s.Value.Select(k => (s.Key, k.Name, k.ThreadGroupSizeX)));

        internal static BurstKernel[] Of(string shader)
            => shaders.TryGetValue(shader ?? "", out BurstKernel[] kernels)
                ? kernels
                : throw new ArgumentException($"{shader}.compute: the CPU device has no ports of its kernels (BurstKernels)", nameof(shader));
    }
}
