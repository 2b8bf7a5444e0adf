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
            ["CountingSort"] = new[]
            {
                BurstKernel.PerThread<CountCells>("CountCells", CountingSort.Threads),
                BurstKernel.PerThread<CountCellsDraining>("CountCellsDraining", CountingSort.Threads),
                BurstKernel.PerGroupOf<SumBlockSums>("SumBlockSums", CountingSort.ScanThreads),
                BurstKernel.PerGroupOf<ScanBlockSums>("ScanBlockSums", CountingSort.ScanThreads),
                BurstKernel.PerThread<WriteCellStarts>("WriteCellStarts", CountingSort.Threads),
                BurstKernel.PerThread<ListCellMembers>("ListCellMembers", CountingSort.Threads),
                BurstKernel.PerThread<ScatterParticles>("ScatterParticles", CountingSort.Threads),
            },
            ["NeighbourGrid"] = new[]
            {
                BurstKernel.PerThread<ComputeCellKeys>("ComputeCellKeys", NeighbourGrid.Threads),
                BurstKernel.PerThread<ComputeCellKeysDraining>("ComputeCellKeysDraining", NeighbourGrid.Threads),
                BurstKernel.PerThread<SortPairs>("SortPairs", NeighbourGrid.Threads),
                BurstKernel.PerThread<FindCellStarts>("FindCellStarts", NeighbourGrid.Threads),
                BurstKernel.PerThread<ReorderParticles>("ReorderParticles", NeighbourGrid.Threads),
            },
            ["NeighbourList"] = new[] { BurstKernel.PerThread<ListNeighbours>("ListNeighbours", 128) },
            ["TimeStep"] = new[]
            {
                BurstKernel.PerThread<ReduceMotion>("ReduceMotion", TimeStep.Threads),
                BurstKernel.PerGroupOf<ChooseTimeStep>("ChooseTimeStep", TimeStep.ChooseThreads),
            },
            ["Integrate"] = new[]
            {
                BurstKernel.PerThread<IntegrateParticles>("Integrate", Integrate.Threads, job => job.By(clock: false)),
                BurstKernel.PerThread<IntegrateParticles>("IntegrateAdaptive", Integrate.Threads, job => job.By(clock: true)),
                BurstKernel.PerThread<Advect>("Advect", Integrate.Threads),
                BurstKernel.PerThread<MoveColliders>("MoveColliders", MoveCollider.Threads),
                BurstKernel.PerThread<MoveCollidersAdaptive>("MoveCollidersAdaptive", MoveCollider.Threads),
            },
            ["Viscosity"] = new[]
            {
                BurstKernel.PerThread<AddViscosityForces>("AddViscosity", 128, job => job.Of(laplacian: false)),
                BurstKernel.PerThread<AddViscosityForces>("AddLaplacianViscosity", 128, job => job.Of(laplacian: true)),
            },
            ["Density"] = new[] { BurstKernel.PerThread<Muller2003Density>("ComputeDensity", Methods.Threads) },
            ["Forces"] = new[] { BurstKernel.PerThread<Muller2003Pressure>("AddPressureForces", Methods.Threads) },
            ["Wcsph"] = new[]
            {
                BurstKernel.PerThread<WcsphDensity>("ComputeDensity", Methods.Threads),
                BurstKernel.PerThread<WcsphPressure>("AddPressureForces", Methods.Threads),
            },
            ["Emitters"] = new[]
            {
                BurstKernel.PerThread<PlanEmission>("PlanEmission", 1),
                BurstKernel.PerThread<EmitParticles>("EmitParticles", Kernels.Emitters.Threads),
            },
            ["ColliderForces"] = new[]
            {
                BurstKernel.PerGroupOf<SumColliderImpulses>("SumColliderImpulses", Kernels.ColliderForces.Threads),
                BurstKernel.PerGroupOf<FinishColliderImpulses>("FinishColliderImpulses", Kernels.ColliderForces.Threads),
            },
            ["Statistics"] = new[]
            {
                BurstKernel.PerThread<ReduceStatistics>("ReduceStatistics", Kernels.Statistics.Threads),
                BurstKernel.PerGroupOf<FinishStatistics>("FinishStatistics", Kernels.Statistics.FinishThreads),
            },
            ["NeighbourStats"] = new[]
            {
                BurstKernel.PerThread<CountNeighbours>("CountNeighbours", NeighbourStats.Threads),
                BurstKernel.PerThread<CountListedNeighbours>("CountListedNeighbours", NeighbourStats.Threads),
            },
            ["Dfsph"] = new[]
            {
                BurstKernel.PerThread<ComputeDensityAndFactor>("ComputeDensityAndFactor", Dfsph.Threads),
                BurstKernel.PerThread<BeginPressureSolve>("BeginDivergenceSolve", Dfsph.Threads, job => job.For(Dfsph.DivergenceSolve)),
                BurstKernel.PerThread<BeginPressureSolve>("BeginDensitySolve", Dfsph.Threads, job => job.For(Dfsph.DensitySolve)),
                BurstKernel.PerThread<ApplyDivergencePressure>("ApplyDivergencePressure", Dfsph.Threads),
                BurstKernel.PerThread<ApplyDensityPressure>("ApplyDensityPressure", Dfsph.Threads),
                BurstKernel.PerGroupOf<ComputeResidual>("ComputeDivergenceResidual", Dfsph.Threads, job => job.For(Dfsph.DivergenceSolve)),
                BurstKernel.PerGroupOf<ComputeResidual>("ComputeDensityResidual", Dfsph.Threads, job => job.For(Dfsph.DensitySolve)),
                BurstKernel.PerGroupOf<FinishIteration>("FinishDivergenceIteration", Dfsph.FinishThreads, job => job.For(Dfsph.DivergenceSolve)),
                BurstKernel.PerGroupOf<FinishIteration>("FinishDensityIteration", Dfsph.FinishThreads, job => job.For(Dfsph.DensitySolve)),
                BurstKernel.PerThread<PredictVelocity>("PredictVelocity", Dfsph.Threads),
                BurstKernel.PerThread<MeasurePressureAcceleration>("MeasurePressureAcceleration", Dfsph.Threads),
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
