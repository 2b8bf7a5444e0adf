using System;
using System.Collections.Generic;

namespace Rill.Sph.Core
{
    /// <summary>How the particles are put into cell order each substep.</summary>
    public enum NeighbourSort
    {
        /// <summary>Count, prefix-sum, scatter: five dispatches at any particle count.</summary>
        Counting,
        /// <summary>Bitonic sort of (key, index) pairs: log2(n) (log2(n) + 1) / 2 passes, deterministic order.</summary>
        Bitonic,
    }

    /// <summary>
    /// Builds the neighbour grid of one substep: CellStarts for the current positions, and the
    /// particle data copied into cell order (SortedPositions, SortedVelocities, SortedIds).
    /// </summary>
    public abstract class SpatialSort : IDisposable
    {
        readonly List<IComputeBuffer> owned = new List<IComputeBuffer>();
        readonly IComputeDevice device;

        protected SpatialSort(IComputeDevice device) => this.device = device;

        /// <summary>The first sorted slot of every cell, CellCount + 1 entries.</summary>
        public IComputeBuffer CellStarts { get; protected set; }

        /// <summary>Bytes of every buffer this sort holds; of them, CellTableBytes scale with the grid.</summary>
        public long Bytes { get; private set; }
        public long CellTableBytes { get; protected set; }

        public abstract void Build();

        protected IComputeBuffer Create(int count, int stride)
        {
            IComputeBuffer buffer = device.CreateBuffer(ComputeBufferKind.Structured, Math.Max(count, 1), stride);
            owned.Add(buffer);
            Bytes += (long)buffer.Count * buffer.Stride;
            return buffer;
        }

        /// <summary>Binds what the kernel that copies particles into cell order reads and writes.</summary>
        protected static void BindCopy(IComputeShader shader, int kernel, ParticleBuffers p)
        {
            shader.SetBuffer(kernel, "Positions", p.Positions);
            shader.SetBuffer(kernel, "Velocities", p.Velocities);
            shader.SetBuffer(kernel, "Ids", p.Ids);
            shader.SetBuffer(kernel, "SortedPositions", p.SortedPositions);
            shader.SetBuffer(kernel, "SortedVelocities", p.SortedVelocities);
            shader.SetBuffer(kernel, "SortedIds", p.SortedIds);
        }

        protected static int Groups(int threads, IComputeShader shader, int kernel)
        {
            int size = shader.GetThreadGroupSizeX(kernel);
            return Math.Max(1, (threads + size - 1) / size);
        }

        public void Dispose()
        {
            foreach (IComputeBuffer b in owned)
                b.Dispose();
            owned.Clear();
        }

        public static SpatialSort Create(NeighbourSort method, IComputeDevice device, ParticleBuffers particles, int cellCount)
            => method == NeighbourSort.Counting
                ? (SpatialSort)new CountingSpatialSort(device, particles, cellCount)
                : new BitonicSpatialSort(device, particles, cellCount);
    }

    /// <summary>The particle buffers a sort reads from and writes to.</summary>
    public sealed class ParticleBuffers
    {
        public int Count;
        public IComputeBuffer Positions, Velocities, Ids;
        public IComputeBuffer SortedPositions, SortedVelocities, SortedIds;
        public IComputeBuffer Constants;
    }

    /// <summary>Shaders/CountingSort.compute.</summary>
    public sealed class CountingSpatialSort : SpatialSort
    {
        /// <summary>CELLS_PER_BLOCK of the shader: cells one thread of the prefix sum covers.</summary>
        public const int CellsPerScanBlock = 128;

        readonly IComputeShader shader;
        readonly int countKernel, sumKernel, scanKernel, startsKernel, scatterKernel;
        readonly int particleCount, blockCount;

        public CountingSpatialSort(IComputeDevice device, ParticleBuffers p, int cellCount) : base(device)
        {
            particleCount = p.Count;
            blockCount = (cellCount + CellsPerScanBlock - 1) / CellsPerScanBlock;
            shader = device.LoadShader("CountingSort");
            countKernel = shader.FindKernel("CountCells");
            sumKernel = shader.FindKernel("SumCellBlocks");
            scanKernel = shader.FindKernel("ScanCellBlocks");
            startsKernel = shader.FindKernel("WriteCellStarts");
            scatterKernel = shader.FindKernel("ScatterParticles");

            IComputeBuffer keys = Create(p.Count, sizeof(uint));
            IComputeBuffer ranks = Create(p.Count, sizeof(uint));
            IComputeBuffer counts = Create(cellCount, sizeof(uint));
            IComputeBuffer blockSums = Create(blockCount, sizeof(uint));
            CellStarts = Create(cellCount + 1, sizeof(uint));
            CellTableBytes = sizeof(uint) * (2L * cellCount + 1 + blockCount);

            shader.SetConstantBuffer("FluidConstants", p.Constants);
            shader.SetBuffer(countKernel, "Positions", p.Positions);
            shader.SetBuffer(countKernel, "SortKeys", keys);
            shader.SetBuffer(countKernel, "CellRanks", ranks);
            shader.SetBuffer(countKernel, "CellCounts", counts);
            shader.SetBuffer(sumKernel, "CellCounts", counts);
            shader.SetBuffer(sumKernel, "CellBlockSums", blockSums);
            shader.SetBuffer(scanKernel, "CellBlockSums", blockSums);
            shader.SetBuffer(scanKernel, "CellStarts", CellStarts);
            shader.SetBuffer(startsKernel, "CellBlockSums", blockSums);
            shader.SetBuffer(startsKernel, "CellCounts", counts);
            shader.SetBuffer(startsKernel, "CellStarts", CellStarts);
            shader.SetBuffer(scatterKernel, "SortKeys", keys);
            shader.SetBuffer(scatterKernel, "CellRanks", ranks);
            shader.SetBuffer(scatterKernel, "CellStarts", CellStarts);
            BindCopy(shader, scatterKernel, p);
        }

        public override void Build()
        {
            shader.Dispatch(countKernel, Groups(particleCount, shader, countKernel), 1, 1);
            shader.Dispatch(sumKernel, Groups(blockCount, shader, sumKernel), 1, 1);
            shader.Dispatch(scanKernel, 1, 1, 1);
            shader.Dispatch(startsKernel, Groups(blockCount, shader, startsKernel), 1, 1);
            shader.Dispatch(scatterKernel, Groups(particleCount, shader, scatterKernel), 1, 1);
        }
    }

    /// <summary>Shaders/NeighbourGrid.compute: cell keys, PairSorter, cell starts by binary search, reorder.</summary>
    public sealed class BitonicSpatialSort : SpatialSort
    {
        readonly IComputeShader shader;
        readonly int keysKernel, startsKernel, reorderKernel;
        readonly int particleCount, sortCount, cellCount;
        readonly PairSorter sorter;

        public BitonicSpatialSort(IComputeDevice device, ParticleBuffers p, int cellCount) : base(device)
        {
            particleCount = p.Count;
            sortCount = PairSorter.PaddedCount(p.Count);
            this.cellCount = cellCount;
            shader = device.LoadShader("NeighbourGrid");
            keysKernel = shader.FindKernel("ComputeCellKeys");
            startsKernel = shader.FindKernel("FindCellStarts");
            reorderKernel = shader.FindKernel("ReorderParticles");
            sorter = new PairSorter(shader);

            IComputeBuffer keys = Create(sortCount, sizeof(uint));
            IComputeBuffer indices = Create(sortCount, sizeof(uint));
            CellStarts = Create(cellCount + 1, sizeof(uint));
            CellTableBytes = sizeof(uint) * (cellCount + 1L);

            shader.SetConstantBuffer("FluidConstants", p.Constants);
            shader.SetBuffer(keysKernel, "Positions", p.Positions);
            shader.SetBuffer(keysKernel, "SortKeys", keys);
            shader.SetBuffer(keysKernel, "SortIndices", indices);
            sorter.Bind(keys, indices, p.Constants);
            shader.SetBuffer(startsKernel, "SortKeys", keys);
            shader.SetBuffer(startsKernel, "CellStarts", CellStarts);
            shader.SetBuffer(reorderKernel, "SortIndices", indices);
            BindCopy(shader, reorderKernel, p);
        }

        public override void Build()
        {
            shader.Dispatch(keysKernel, Groups(sortCount, shader, keysKernel), 1, 1);
            sorter.Sort(sortCount);
            shader.Dispatch(startsKernel, Groups(cellCount + 1, shader, startsKernel), 1, 1);
            shader.Dispatch(reorderKernel, Groups(particleCount, shader, reorderKernel), 1, 1);
        }
    }
}
