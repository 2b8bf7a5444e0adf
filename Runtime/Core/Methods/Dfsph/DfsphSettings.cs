using System;
using System.Collections.Generic;
using Constant = Rill.Sph.Core.KernelConstants<Rill.Sph.Core.FluidSettings>.Field;

namespace Rill.Sph.Core
{
    /// <summary>
    /// The parameters of the Dfsph method only (Documentation~/methods.md, "Dfsph"). Each field is a row of Table, which
    /// holds its doc, range and key; its initialiser is its default.
    /// </summary>
    [Serializable]
    public sealed class DfsphSettings
    {
        public float MaxDensityError = 5e-4f;
        public float MaxDivergenceError = 1e-3f;
        public int MaxIterations = 100;
        public int MinDensityIterations = 2;
        public int MinDivergenceIterations = 1;
        public bool DivergenceSolve = true;
        public float WarmStart = 0.75f;
        public float DivergenceWarmStart = 0.5f;
        public float ChebyshevRho = 0.95f;
        public int ChebyshevStart = 1;

        public static readonly SettingsTable Table = new SettingsTable(() => new DfsphSettings())
        {
            Setting.Number(nameof(MaxDensityError), (DfsphSettings s) => ref s.MaxDensityError, Interval.Closed(1e-6f, 0.1f),
                "The constant-density solve stops when its mean residual is at most this: the predicted compression max(ρ*/ρ0 − 1, 0), " +
                "and |ρ*/ρ0 − 1| where a particle carries pressure (methods.md, \"Dfsph\")."),
            Setting.Number(nameof(MaxDivergenceError), (DfsphSettings s) => ref s.MaxDivergenceError, Interval.Closed(1e-6f, 1f),
                "The divergence-free solve stops when dt times the mean compression rate is at most this."),
            Setting.Integer(nameof(MaxIterations), (DfsphSettings s) => ref s.MaxIterations, 1, MaxIterationLimit,
                "Most iterations of either solve in one substep."),
            Setting.Integer(nameof(MinDensityIterations), (DfsphSettings s) => ref s.MinDensityIterations, 0, s => s.MaxIterations, nameof(MaxIterations),
                "Fewest iterations of the constant-density solve, however small the error."),
            Setting.Integer(nameof(MinDivergenceIterations), (DfsphSettings s) => ref s.MinDivergenceIterations, 0, s => s.MaxIterations, nameof(MaxIterations),
                "Fewest iterations of the divergence-free solve."),
            Setting.Flag(nameof(DivergenceSolve), (DfsphSettings s) => ref s.DivergenceSolve,
                "Run the divergence-free solve (Bender & Koschier 2017, sec. 4.2); off saves work and costs stability."),
            Setting.Number(nameof(WarmStart), (DfsphSettings s) => ref s.WarmStart, Interval.Closed(0f, 1f),
                "Share of the last substep's pressure the constant-density solve starts from (0 = cold start, 1 = all of it), where this " +
                "substep's predicted density exceeds ρ0. All of it is safe: the stop test counts a carried pressure that makes the fluid expand as error."),
            Setting.Number(nameof(DivergenceWarmStart), (DfsphSettings s) => ref s.DivergenceWarmStart, Interval.Closed(0f, 1f),
                "Share of the last substep's pressure the divergence-free solve starts from, where the flow compresses."),
            Setting.Number(nameof(ChebyshevRho), (DfsphSettings s) => ref s.ChebyshevRho, Interval.ClosedOpen(0f, 1f),
                "The Chebyshev semi-iteration's estimate of the Jacobi iteration's spectral radius (both solves): after chebyshevStart plain " +
                "rounds, each round's increment is ω_k times the Jacobi correction plus (ω_k − 1) times the last one. 0.95 took the fewest " +
                "rounds of 0.9, 0.95 and 0.98 (methods.md, \"Dfsph\").", note: "0: off"),
            Setting.Integer(nameof(ChebyshevStart), (DfsphSettings s) => ref s.ChebyshevStart, 0, s => s.MaxIterations, nameof(MaxIterations),
                "Plain Jacobi rounds before the Chebyshev semi-iteration starts."),
        };

        /// <summary>
        /// The cbuffer DfsphConstants of Dfsph.compute, in its order: a setting the kernels read is a field here too
        /// (DfsphConstants.g.cs and DfsphConstants.cs.hlsl are generated from it).
        /// </summary>
        public static readonly KernelConstants<FluidSettings> Constants = new KernelConstants<FluidSettings>("DfsphConstants",
            Constant.Float(nameof(MaxDensityError), s => s.Dfsph.MaxDensityError,
                "stop: mean residual of rho* / rho0 - 1 (Complementarity in Dfsph.compute)"),
            Constant.Float(nameof(MaxDivergenceError), s => s.Dfsph.MaxDivergenceError, "stop: dt * mean residual of D(rho / rho0) / Dt"),
            Constant.Float(nameof(WarmStart), s => s.Dfsph.WarmStart,
                "share of the last substep's pressure the constant-density solve starts from"),
            Constant.Uint(nameof(MaxIterations), s => (uint)s.Dfsph.MaxIterations, "most iterations of either solve"),
            Constant.Uint(nameof(MinDensityIterations), s => (uint)s.Dfsph.MinDensityIterations, "fewest iterations of the constant-density solve"),
            Constant.Uint(nameof(MinDivergenceIterations), s => (uint)s.Dfsph.MinDivergenceIterations, "fewest iterations of the divergence-free solve"),
            Constant.Float(nameof(DivergenceWarmStart), s => s.Dfsph.DivergenceWarmStart,
                "share of the last substep's pressure the divergence-free solve starts from"),
            Constant.Uint("SparseNeighbours", s => (uint)SparseNeighbours(s.SmoothingRadius / s.ParticleSpacing),
                "fewer neighbours (images included) and the divergence-free solve leaves a particle out"),
            Constant.Float("Relaxation", s => (float)DfsphConstants.RelaxationFor(s.SmoothingRadius / s.ParticleSpacing),
                "omega: the share of each Jacobi correction both solves take (DfsphConstants.RelaxationFor)"),
            Constant.Float(nameof(ChebyshevRho), s => s.Dfsph.ChebyshevRho,
                "the Chebyshev semi-iteration's spectral radius estimate; 0: plain Jacobi"),
            Constant.Uint(nameof(ChebyshevStart), s => (uint)s.Dfsph.ChebyshevStart, "plain rounds before the semi-iteration starts"));

        public const int MaxIterationLimit = 1000;

        /// <summary>
        /// Fewest neighbours, images of the walls included, for the divergence-free solve to take a particle in: 3/4 of a
        /// cubic lattice's count at h = ratio s (20 at h = 2 s, SPlisHSPlasH's fixed bound).
        /// </summary>
        public static int SparseNeighbours(double ratio) => (int)Math.Round(0.75 * CubicLattice.NeighbourCount(ratio), MidpointRounding.AwayFromZero);

        public DfsphSettings Clone() => (DfsphSettings)MemberwiseClone();

        /// <summary>Every row of Table equal.</summary>
        public bool SameAs(DfsphSettings o) => Table.Same(this, o);
    }
}
