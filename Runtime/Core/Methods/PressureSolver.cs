using System;

namespace Rill.Sph.Core
{
    /// <summary>
    /// One pressure method's passes. FluidSolver sorts the particles into cell order, then calls
    /// Substep, which runs the method's passes and the shared ones (non-pressure forces, the clock,
    /// the integrator) in the order the method needs. A method holds only its own per-particle data.
    /// </summary>
    public abstract class PressureSolver : IDisposable
    {
        protected readonly SubstepContext Context;

        protected PressureSolver(SubstepContext context) => Context = context;

        /// <summary>Whether the substep's dt comes from the clock on the GPU (else it is TimeStep, kept on the CPU).</summary>
        public abstract bool UsesClock(FluidSettings settings);

        /// <summary>
        /// Whether the method's first pass lists the neighbours itself (Shaders/Common/NeighbourList.hlsl,
        /// LIST_NEIGHBOURS) because it visits every candidate anyway; otherwise FluidSolver lists them after the sort.
        /// </summary>
        public virtual bool ListsNeighbours => false;

        /// <summary>(Re)binds every buffer the method's kernels declare; called again when the grid is rebuilt.</summary>
        public abstract void Bind();

        /// <summary>New settings of the same method: rewrite the method's constants.</summary>
        public virtual void ApplySettings(FluidSettings settings) { }

        /// <summary>One substep after the sort.</summary>
        public abstract void Substep(FluidSettings settings);

        /// <summary>Pressure (Pa) per sorted slot, from what ReadState read back.</summary>
        public abstract void ReadPressures(ParticleState slots, FluidSettings settings);

        /// <summary>Solver iterations of the last substep, for methods that iterate.</summary>
        public virtual SolverIterations LastIterations => default;

        /// <summary>Mean iterations per substep of each solve since this method started, and the solves that stopped at MaxIterations.</summary>
        public virtual (double density, double divergence, long atLimit) MeanIterations => (0, 0, 0);

        public virtual void Dispose() { }

        public static PressureSolver Create(PressureMethod method, SubstepContext context, FluidSettings settings) => method switch
        {
            PressureMethod.Muller2003 => new Muller2003Solver(context),
            PressureMethod.Wcsph => new WcsphSolver(context, settings),
            PressureMethod.Dfsph => new DfsphSolver(context, settings),
            _ => throw new ArgumentOutOfRangeException(nameof(method), method, "Dfsph, Wcsph or Muller2003"),
        };
    }

    /// <summary>What an iterative method's two solves did in one substep.</summary>
    public struct SolverIterations
    {
        public int Divergence, Density;
        /// <summary>The final mean errors: dt times the mean compression rate, and the mean compression.</summary>
        public float DivergenceError, DensityError;
        /// <summary>True when a solve stopped at MaxIterations instead of its error bound.</summary>
        public bool HitLimit;
    }
}
