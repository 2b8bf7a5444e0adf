using System;
using System.Collections.Generic;
using Rill.Sph.Core;
using Unity.Collections;
using Unity.Jobs;
using Unity.Mathematics;

namespace Rill.Sph
{
    /// <summary>
    /// FluidSolver's pipeline on the CPU with Burst jobs: the same equations, grid and order of
    /// passes, for platforms without compute shaders (WebGL, -nographics CI).
    /// </summary>
    public sealed class BurstFluidSolver : IDisposable
    {
        const int BatchSize = 64;

        NativeArray<float4> positions, velocities, sortedPositions, sortedVelocities, forces;
        NativeArray<int> ids, sortedIds, cellKeys, cellStarts, cellCursors;
        NativeArray<float> densities, timeStep;
        FluidSettings settings;
        SphMath math;
        double simulatedTime;

        public BurstFluidSolver(FluidScene scene)
        {
            scene.ThrowIfInvalid();
            RequireMuller2003(scene.Settings);
            Container = scene.Container;
            settings = scene.Settings.Clone();

            List<FluidParticle> initial = ParticleLattice.Fill(scene);
            int n = ParticleCount = initial.Count;
            positions = Allocate<float4>(n);
            velocities = Allocate<float4>(n);
            sortedPositions = Allocate<float4>(n);
            sortedVelocities = Allocate<float4>(n);
            forces = Allocate<float4>(n);
            ids = Allocate<int>(n);
            sortedIds = Allocate<int>(n);
            cellKeys = Allocate<int>(n);
            densities = Allocate<float>(n);
            timeStep = Allocate<float>(1);
            for (int i = 0; i < n; i++)
            {
                System.Numerics.Vector3 x = initial[i].Position, v = initial[i].Velocity;
                positions[i] = new float4(x.X, x.Y, x.Z, 0);
                velocities[i] = new float4(v.X, v.Y, v.Z, 0);
                ids[i] = i;
            }
            Configure();
        }

        public int ParticleCount { get; }
        public Box Container { get; }
        public FluidSettings Settings => settings.Clone();
        public long StepCount { get; private set; }
        public double SimulatedTime => simulatedTime;

        /// <summary>Positions in the order of the last substep (xyz; w unused); valid until the next Step.</summary>
        public NativeArray<float4> Positions => positions;
        public NativeArray<float4> Velocities => velocities;

        /// <summary>Replaces the settings, as FluidSolver.ApplySettings does.</summary>
        public void ApplySettings(FluidSettings newSettings)
        {
            RequireMuller2003(newSettings);
            var problems = new List<SettingsProblem>(newSettings.Validate());
            if (problems.Count == 0)
                CellGrid.CheckCellCount(Container, newSettings.SmoothingRadius, problems);
            if (problems.Count > 0)
                throw new FluidSettingsException(problems);
            settings = newSettings.Clone();
            Configure();
        }

        public void Step(int substeps = 1)
        {
            bool viscous = settings.Viscosity > 0;
            JobHandle handle = default;
            for (int s = 0; s < substeps; s++)
            {
                handle = new ComputeCellKeysJob { Positions = positions, CellKeys = cellKeys, M = math }
                    .Schedule(ParticleCount, BatchSize, handle);
                handle = new CountingSortJob
                {
                    CellKeys = cellKeys, Positions = positions, Velocities = velocities, Ids = ids,
                    CellStarts = cellStarts, CellCursors = cellCursors,
                    SortedPositions = sortedPositions, SortedVelocities = sortedVelocities, SortedIds = sortedIds,
                }.Schedule(handle);
                handle = new ComputeDensityJob { SortedPositions = sortedPositions, CellStarts = cellStarts, Densities = densities, M = math }
                    .Schedule(ParticleCount, BatchSize, handle);
                handle = new ComputeForcesJob
                {
                    SortedPositions = sortedPositions, SortedVelocities = sortedVelocities, Densities = densities,
                    CellStarts = cellStarts, Forces = forces, M = math, Viscous = viscous,
                }.Schedule(ParticleCount, BatchSize, handle);
                if (settings.AdaptiveTimeStep)
                    handle = new ChooseTimeStepJob
                    {
                        SortedVelocities = sortedVelocities, Forces = forces, Densities = densities, TimeStep = timeStep, M = math,
                    }.Schedule(handle);
                handle = new IntegrateJob
                {
                    SortedPositions = sortedPositions, SortedVelocities = sortedVelocities, SortedIds = sortedIds,
                    Densities = densities, Forces = forces, TimeStep = timeStep,
                    Positions = positions, Velocities = velocities, Ids = ids, M = math,
                }.Schedule(ParticleCount, BatchSize, handle);
                if (settings.AdaptiveTimeStep)
                {
                    handle.Complete();
                    simulatedTime += timeStep[0];
                }
                else
                {
                    simulatedTime += settings.TimeStep;
                }
                StepCount++;
            }
            handle.Complete();
        }

        /// <summary>Every particle, indexed by id, as FluidSolver.ReadState gives it.</summary>
        public ParticleState ReadState()
        {
            var state = new ParticleState(ParticleCount);
            for (int i = 0; i < ParticleCount; i++)
            {
                int id = ids[i];
                state.Positions[id] = ToVector(positions[i]);
                state.Velocities[id] = ToVector(velocities[i]);
                state.Densities[id] = densities[i];
                state.Forces[id] = ToVector(forces[i]);
            }
            return state;
        }

        public void Dispose()
        {
            Free(ref positions);
            Free(ref velocities);
            Free(ref sortedPositions);
            Free(ref sortedVelocities);
            Free(ref forces);
            Free(ref ids);
            Free(ref sortedIds);
            Free(ref cellKeys);
            Free(ref cellStarts);
            Free(ref cellCursors);
            Free(ref densities);
            Free(ref timeStep);
        }

        // Through the field itself: a disposed copy would leave the field claiming IsCreated.
        static void Free<T>(ref NativeArray<T> array) where T : struct
        {
            if (array.IsCreated) array.Dispose();
            array = default;
        }

        void Configure()
        {
            var grid = new CellGrid(Container, settings.SmoothingRadius);
            math = SphMath.From(FluidConstants.Create(settings, Container, grid, ParticleCount));
            timeStep[0] = settings.TimeStep;
            if (!cellStarts.IsCreated || cellStarts.Length != grid.CellCount + 1)
            {
                Free(ref cellStarts);
                Free(ref cellCursors);
                cellStarts = Allocate<int>(grid.CellCount + 1);
                cellCursors = Allocate<int>(grid.CellCount);
            }
        }

        static NativeArray<T> Allocate<T>(int length) where T : struct
            => new NativeArray<T>(Math.Max(length, 1), Allocator.Persistent);

        static System.Numerics.Vector4 ToVector(float4 v) => new System.Numerics.Vector4(v.x, v.y, v.z, v.w);

        // The jobs mirror the Muller2003 kernels; Wcsph and Dfsph run on the compute shaders only (so far).
        static void RequireMuller2003(FluidSettings s)
        {
            if (s.Method != PressureMethod.Muller2003)
                throw new ArgumentException($"Method = {s.Method}: the Burst solver runs Muller2003 only; use the Compute Shaders backend for {s.Method}", "Method");
        }
    }
}
