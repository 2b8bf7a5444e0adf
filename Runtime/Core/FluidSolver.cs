using System;
using System.Collections.Generic;
using System.Numerics;

namespace Rill.Sph.Core
{
    /// <summary>
    /// The scheduler of a substep on a compute device: the particles into cell order (SpatialSort),
    /// then the pressure method's passes around the shared ones (non-pressure forces, the clock, the
    /// integrator with its counted safety clamp). The method is Settings.Method (Documentation~/methods.md).
    /// The particle state stays in the order of the last sort; Ids says which particle is where.
    /// </summary>
    public sealed class FluidSolver : IDisposable
    {
        const int Float4 = 16;

        readonly IComputeDevice device;
        readonly List<IComputeBuffer> owned = new List<IComputeBuffer>();
        readonly ParticleBuffers particles;
        readonly SubstepContext context;

        IComputeShader neighbourStats;
        IComputeBuffer neighbourCounts;
        PressureSolver method;
        double fixedStepTime;
        SpatialSort spatialSort;
        NeighbourList neighbourList;
        bool listNeighbours = true;
        FluidSettings settings;
        CellGrid grid;
        bool disposed;

        public FluidSolver(IComputeDevice device, FluidScene scene)
        {
            scene.ThrowIfInvalid();
            this.device = device;
            Container = scene.Container;
            settings = scene.Settings.Clone();
            grid = new CellGrid(Container, settings.SmoothingRadius);

            List<FluidParticle> initial = ParticleLattice.Fill(scene);
            int n = ParticleCount = initial.Count;

            // A device can refuse a shader or a buffer halfway; nothing created so far may leak.
            try
            {
                particles = new ParticleBuffers
                {
                    Count = n,
                    Positions = Create(ComputeBufferKind.Structured, n, Float4),
                    Velocities = Create(ComputeBufferKind.Structured, n, Float4),
                    Ids = Create(ComputeBufferKind.Structured, n, sizeof(uint)),
                    SortedPositions = Create(ComputeBufferKind.Structured, n, Float4),
                    SortedVelocities = Create(ComputeBufferKind.Structured, n, Float4),
                    SortedIds = Create(ComputeBufferKind.Structured, n, sizeof(uint)),
                    Constants = Create(ComputeBufferKind.Constant, 1, System.Runtime.InteropServices.Marshal.SizeOf<FluidConstants>()),
                };
                context = new SubstepContext(device, particles, owned)
                {
                    Densities = Create(ComputeBufferKind.Structured, n, sizeof(float)),
                    Forces = Create(ComputeBufferKind.Structured, n, Float4),
                    Penetrations = Create(ComputeBufferKind.Structured, 2, sizeof(uint)),
                };
                context.Integrator = new Integrator(context);

                var positions = new Vector4[n];
                var velocities = new Vector4[n];
                var ids = new uint[n];
                for (int i = 0; i < n; i++)
                {
                    positions[i] = new Vector4(initial[i].Position, 0);
                    velocities[i] = new Vector4(initial[i].Velocity, 0);
                    ids[i] = (uint)i;
                }
                Positions.SetData(positions);
                Velocities.SetData(velocities);
                Ids.SetData(ids);

                WriteConstants();
                CreateNeighbourList();
                CreateMethod();
                CreateSpatialSort();
            }
            catch
            {
                Dispose();
                throw;
            }
        }

        public int ParticleCount { get; }
        public Box Container { get; }
        public CellGrid Grid => grid;
        public FluidSettings Settings => settings.Clone();
        public PressureMethod Method => settings.Method;
        public string DeviceName => device.Name;
        public long StepCount { get; private set; }

        /// <summary>Seconds simulated so far. When the GPU keeps the clock, this waits for it.</summary>
        public double SimulatedTime => fixedStepTime + (context?.Clock?.ReadClock().time ?? 0);

        /// <summary>The shortest and longest clocked substep so far (s); (0, 0) if the clock never ran.</summary>
        public (double shortest, double longest) AdaptiveStepRange => context?.Clock?.ReadRange() ?? (0, 0);

        /// <summary>What the iterative method's solves did in the last substep (zeros for the explicit methods).</summary>
        public SolverIterations LastIterations => method.LastIterations;

        /// <summary>Mean iterations per substep of the constant-density and divergence-free solves, and how many solves stopped at MaxIterations.</summary>
        public (double density, double divergence, long atLimit) MeanIterations => method.MeanIterations;

        /// <summary>Particle state, in the cell order of the last substep (float4 xyz; w is the method's own, e.g. Dfsph's pressure).</summary>
        public IComputeBuffer Positions => particles.Positions;
        public IComputeBuffer Velocities => particles.Velocities;
        /// <summary>The particle id in each slot of Positions and Velocities.</summary>
        public IComputeBuffer Ids => particles.Ids;
        public IComputeBuffer Densities => context.Densities;
        /// <summary>Force density of the forces the method computed in the last substep (N/m^3), gravity excluded.</summary>
        public IComputeBuffer Forces => context.Forces;
        public IComputeBuffer CellStarts => spatialSort.CellStarts;

        /// <summary>Bytes of GPU memory this solver holds: per-particle buffers, and the tables that scale with the grid.</summary>
        public (long particles, long cellTable) MemoryBytes
        {
            get
            {
                long total = spatialSort.Bytes + neighbourList.Bytes;
                foreach (IComputeBuffer b in owned)
                    total += (long)b.Count * b.Stride;
                return (total - spatialSort.CellTableBytes, spatialSort.CellTableBytes);
            }
        }

        /// <summary>Replaces the settings; the particles stay. A new SmoothingRadius or Sort rebuilds the grid, a new Method its passes.</summary>
        public void ApplySettings(FluidSettings newSettings)
        {
            ThrowIfDisposed();
            var problems = new List<SettingsProblem>(newSettings.Validate());
            if (problems.Count == 0)
                CellGrid.CheckCellCount(Container, newSettings.SmoothingRadius, problems);
            if (problems.Count > 0)
                throw new FluidSettingsException(problems);

            bool regrid = newSettings.SmoothingRadius != settings.SmoothingRadius || newSettings.Sort != settings.Sort;
            bool relist = (listNeighbours && NeighbourList.Fits(newSettings)) != neighbourList.Words > 0;
            bool newMethod = newSettings.Method != settings.Method;
            settings = newSettings.Clone();
            grid = new CellGrid(Container, settings.SmoothingRadius);
            WriteConstants();
            if (newMethod)
            {
                method.Dispose();
                CreateMethod();
            }
            else
            {
                method.ApplySettings(settings);
            }
            if (regrid)
                spatialSort.Dispose();
            if (relist)
            {
                neighbourList.Dispose();
                CreateNeighbourList();
            }
            if (regrid || newMethod)
                CreateSpatialSort();
            else if (relist)
                Bind();
        }

        public void Step(int substeps = 1)
        {
            ThrowIfDisposed();
            bool clocked = method.UsesClock(settings);
            if (EnsureClock())
                Bind();
            for (int s = 0; s < substeps; s++)
            {
                spatialSort.Build();
                if (!method.ListsNeighbours)
                    neighbourList.Build(spatialSort.CellStarts);
                method.Substep(settings);
                if (!clocked)
                    fixedStepTime += settings.TimeStep;
                StepCount++;
            }
        }

        /// <summary>
        /// Since the start, the particles of the fluid body (rho at least 0.9 rho0) that the safety clamp caught,
        /// each one a failure of the boundary to hold it by pressure; and the spray particles it caught, for which
        /// the clamp is the collision with the wall (no pressure acts on a particle with too few neighbours).
        /// </summary>
        public (long penetrations, long sprayContacts) ClampCatches
        {
            get
            {
                var count = new uint[2];
                context.Penetrations.GetData(count);
                return (count[0], count[1]);
            }
        }

        /// <summary>Reads every particle back, indexed by id.</summary>
        public ParticleState ReadState()
        {
            ThrowIfDisposed();
            int n = ParticleCount;
            var slots = new ParticleState(n);
            var ids = new uint[n];
            Ids.GetData(ids);
            Positions.GetData(slots.Positions);
            Velocities.GetData(slots.Velocities);
            Densities.GetData(slots.Densities);
            Forces.GetData(slots.Forces);
            method.ReadPressures(slots, settings);

            var (penetrations, contacts) = ClampCatches;
            var state = new ParticleState(n) { Penetrations = penetrations, SprayContacts = contacts };
            for (int i = 0; i < n; i++)
            {
                uint id = ids[i];
                state.Positions[id] = slots.Positions[i];
                state.Velocities[id] = slots.Velocities[i];
                state.Densities[id] = slots.Densities[i];
                state.Forces[id] = slots.Forces[i];
                state.Pressures[id] = slots.Pressures[i];
            }
            return state;
        }

        /// <summary>
        /// Sorts the current positions and counts, per particle id, what the neighbour search visits.
        /// A diagnostic: it changes no particle state.
        /// </summary>
        public NeighbourCount[] CountNeighbours() => Count("CountNeighbours");

        /// <summary>
        /// Sorts the current positions, lists their neighbours, and counts, per particle id, the neighbours a
        /// pass reads: from the list, or from the rows where a particle overflowed it (Candidates = WithinRadius).
        /// A diagnostic: it changes no particle state.
        /// </summary>
        public NeighbourCount[] CountListedNeighbours() => Count("CountListedNeighbours");

        /// <summary>Words per particle of the neighbour list; 0 when it is off.</summary>
        public int NeighbourListWords => neighbourList.Words;

        /// <summary>
        /// Whether the passes read a neighbour list built once per substep (on by default wherever the settings
        /// let it fit, NeighbourList.Fits) or search the cells each time. Either way they add the same terms in
        /// the same order, so the results are the same bit for bit; off saves NeighbourList.ListWords * 4 bytes per
        /// particle and costs time.
        /// </summary>
        public bool ListNeighbours
        {
            get => listNeighbours;
            set
            {
                ThrowIfDisposed();
                if (value == listNeighbours) return;
                listNeighbours = value;
                neighbourList.Dispose();
                CreateNeighbourList();
                Bind();
            }
        }

        /// <summary>Particles whose neighbours did not fit in the list the last substep (or count) built; the passes search the rows for them.</summary>
        public int NeighbourListOverflows() => neighbourList.CountOverflows();

        NeighbourCount[] Count(string kernelName)
        {
            ThrowIfDisposed();
            if (neighbourStats == null)
            {
                neighbourStats = device.LoadShader("NeighbourStats");
                neighbourCounts = Create(ComputeBufferKind.Structured, ParticleCount, 16);
            }
            int kernel = neighbourStats.FindKernel(kernelName);
            neighbourStats.SetConstantBuffer("FluidConstants", particles.Constants);
            neighbourStats.SetBuffer(kernel, "CellStarts", CellStarts);
            neighbourStats.SetBuffer(kernel, "SortedPositions", particles.SortedPositions);
            neighbourStats.SetBuffer(kernel, "SortedIds", particles.SortedIds);
            neighbourStats.SetBuffer(kernel, "NeighbourCounts", neighbourCounts);
            neighbourList.Bind(neighbourStats, kernel);

            spatialSort.Build();
            neighbourList.Build(spatialSort.CellStarts);
            neighbourStats.Dispatch(kernel, SubstepContext.GroupsFor(ParticleCount, neighbourStats, kernel), 1, 1);

            var slots = new NeighbourCount[ParticleCount];
            var ids = new uint[ParticleCount];
            neighbourCounts.GetData(slots);
            particles.SortedIds.GetData(ids);
            var byId = new NeighbourCount[ParticleCount];
            for (int i = 0; i < slots.Length; i++)
                byId[ids[i]] = slots[i];
            return byId;
        }

        public void Dispose()
        {
            if (disposed) return;
            disposed = true;
            spatialSort?.Dispose();
            neighbourList?.Dispose();
            method?.Dispose();
            context?.Clock?.Dispose();
            foreach (IComputeBuffer b in owned)
                b.Dispose();
            owned.Clear();
        }

        void WriteConstants()
            => particles.Constants.SetData(new[] { FluidConstants.Create(settings, Container, grid, ParticleCount) });

        void CreateMethod()
        {
            method = PressureSolver.Create(settings.Method, context, settings);
            EnsureClock();
        }

        // The clock is made once, when a method first needs it (Muller2003 only with AdaptiveTimeStep); true if it was made now.
        bool EnsureClock()
        {
            if (context.Clock != null || !method.UsesClock(settings)) return false;
            context.Clock = new StepClock(device, particles, context.Densities, context.Forces, settings.TimeStep);
            return true;
        }

        void CreateNeighbourList()
        {
            neighbourList = new NeighbourList(device, particles, listNeighbours && NeighbourList.Fits(settings));
            context.Neighbours = neighbourList;
        }

        void CreateSpatialSort()
        {
            spatialSort = SpatialSort.Create(settings.Sort, device, particles, grid.CellCount);
            Bind();
        }

        // Binds every buffer each kernel declares, by the name it declares it under.
        void Bind()
        {
            context.CellStarts = spatialSort.CellStarts;
            context.Integrator.Bind(context.Clock);
            method.Bind();
        }

        IComputeBuffer Create(ComputeBufferKind kind, int count, int stride)
        {
            IComputeBuffer buffer = device.CreateBuffer(kind, Math.Max(count, 1), stride);
            owned.Add(buffer);
            return buffer;
        }

        void ThrowIfDisposed()
        {
            if (disposed) throw new ObjectDisposedException(nameof(FluidSolver));
        }
    }
}
