using System;
using System.Collections.Generic;

namespace Rill.Sph.Core
{
    /// <summary>The parameters of the Dfsph method only (Documentation~/methods.md, "Dfsph").</summary>
    [Serializable]
    public sealed class DfsphSettings
    {
        /// <summary>The constant-density solve stops when the mean compression max(rho / rho0 - 1, 0) is at most this.</summary>
        public float MaxDensityError = 5e-4f;

        /// <summary>The divergence-free solve stops when dt times the mean compression rate is at most this.</summary>
        public float MaxDivergenceError = 1e-3f;

        /// <summary>Fewest iterations of the constant-density solve, however small the error.</summary>
        public int MinDensityIterations = 2;

        /// <summary>Fewest iterations of the divergence-free solve.</summary>
        public int MinDivergenceIterations = 1;

        /// <summary>Most iterations of either solve in one substep.</summary>
        public int MaxIterations = 100;

        /// <summary>Run the divergence-free solve (Bender &amp; Koschier 2017, sec. 4.2); off saves work and costs stability.</summary>
        public bool DivergenceSolve = true;

        /// <summary>
        /// Share of the last substep's pressure the constant-density solve starts from (0 = cold start, 1 = all of it).
        /// All of it makes the warm start an integrator in the loop: a resting column bounces on the floor, its pressure
        /// cycling between 0 and ten times hydrostatic; 3/4 lets it settle (Documentation~/methods.md, "Dfsph").
        /// </summary>
        public float WarmStart = 0.75f;

        public const int MaxIterationLimit = 1000;

        public DfsphSettings Clone() => (DfsphSettings)MemberwiseClone();

        internal void Validate(List<SettingsProblem> problems)
        {
            FluidSettings.InRange(problems, "Dfsph." + nameof(MaxDensityError), MaxDensityError, 1e-6f, 0.1f, "a number in [1e-06, 0.1]");
            FluidSettings.InRange(problems, "Dfsph." + nameof(MaxDivergenceError), MaxDivergenceError, 1e-6f, 1f, "a number in [1e-06, 1]");
            FluidSettings.InRange(problems, "Dfsph." + nameof(WarmStart), WarmStart, 0f, 1f, "a number in [0, 1]");
            if (MaxIterations < 1 || MaxIterations > MaxIterationLimit)
                problems.Add(new SettingsProblem("Dfsph." + nameof(MaxIterations), MaxIterations.ToString(), $"an integer in [1, {MaxIterationLimit}]"));
            if (MinDensityIterations < 0 || MinDensityIterations > MaxIterations)
                problems.Add(new SettingsProblem("Dfsph." + nameof(MinDensityIterations), MinDensityIterations.ToString(), $"an integer in [0, MaxIterations = {MaxIterations}]"));
            if (MinDivergenceIterations < 0 || MinDivergenceIterations > MaxIterations)
                problems.Add(new SettingsProblem("Dfsph." + nameof(MinDivergenceIterations), MinDivergenceIterations.ToString(), $"an integer in [0, MaxIterations = {MaxIterations}]"));
        }
    }
}
