using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Rill.Sph.Core;

namespace Rill.Sph.Host.Validation
{
    /// <summary>
    /// `rill validate --sweep`: the dam break and the tank over a grid of resolutions, time steps and
    /// stiffnesses; cost (wall seconds per simulated second) against error, with the Pareto front.
    /// </summary>
    public static class Sweep
    {
        /// <summary>32,768-particle dam break on 2 vCPUs, as given in the issue that asked for this sweep
        /// (SPlisHSPlasH 2.16 with OpenMP; Lague's Fluid-Sim kernels replayed on lavapipe): wall s per
        /// simulated s, and mean density error.</summary>
        public static readonly (double cost, double error, string label)[] DensityReferences =
        {
            (17, 0.00044, "SPlisHSPlasH DFSPH"),
            (68, 0.003, "SPlisHSPlasH WCSPH"),
            (42, 0.00043, "SPlisHSPlasH PBF"),
            (15, 0.03, "Lague (3-10%)"),
        };

        /// <summary>SPlisHSPlasH's DFSPH on the same scene and cores, as issue 7 gives it: wall s per simulated s.</summary>
        public const double CpuDfsphCost = 74;

        public static IEnumerable<CaseResult> Run(IComputeDevice device, string outDir, TextWriter stdout)
        {
            var front = new List<(double cost, double error, string label, string group)>();
            var density = new List<(double cost, double error, string label, string group)>();
            var rows = new List<Dictionary<string, object>>();
            var settings = new List<(PressureMethod method, int across, int deep, float stiffness, double courant)>();
            foreach (int across in new[] { 12, 16, 24, 32 })
            {
                foreach (float stiffness in new[] { 300f, 1000f, 3000f })
                foreach (double courant in new[] { 0.25, 0.45 })
                    settings.Add((PressureMethod.Muller2003, across, 4, stiffness, courant));
                foreach (double courant in new[] { 0.25, 0.45 })
                    settings.Add((PressureMethod.Dfsph, across, 4, 0, courant));
                settings.Add((PressureMethod.Wcsph, across, 4, 0, 0.25));
            }
            // The size the reference figures were measured at: 32 x 64 x 16 = 32,768 particles.
            settings.Add((PressureMethod.Muller2003, 32, 16, 1000f, 0.45));
            foreach (double courant in new[] { 0.25, 0.45 })
                settings.Add((PressureMethod.Dfsph, 32, 16, 0, courant));

            (double cost, double compression)? bestReference = null;
            foreach (var (method, across, deep, stiffness, courant) in settings)
            {
                float s = 0.2f / across;
                var scene = Cases.DamBreakScene(CaseSize.Small, s, stiffness, depthInSpacings: deep, method: method);
                string label = $"{method}, a/s {across}" + (deep != 4 ? $" x {deep} deep" : "");
                if (method == PressureMethod.Muller2003)
                {
                    // A fixed step of courant h / sqrt(k); the explicit method's cost is set by it.
                    scene.Settings.TimeStep = (float)(courant * scene.Settings.SmoothingRadius / scene.Settings.SoundSpeed);
                    label += $", k {stiffness}, dt {courant} h/c";
                }
                else
                {
                    // The clock chooses each step; courant is its lambda (h / (c + v_max) and sqrt(h / a_max)).
                    scene.Settings.CourantNumber = (float)courant;
                    label += $", lambda {courant}";
                }
                Cases.DamBreakResult d = Cases.DamBreak(device, scene);
                double cost = d.WallSeconds / d.SimulatedSeconds;
                double compression = d.Final.MeanCompression;
                string group = method.ToString();
                front.Add((cost, d.MeanError, label, group));
                density.Add((cost, Math.Max(compression, 1e-6), label, group));
                if (method == PressureMethod.Dfsph && deep == 16 && compression <= 1e-3 && (bestReference == null || cost < bestReference.Value.cost))
                    bestReference = (cost, compression);
                rows.Add(new Dictionary<string, object>
                {
                    ["label"] = label, ["method"] = group, ["particles"] = d.Particles, ["wallSecondsPerSimulatedSecond"] = cost,
                    ["frontMeanError"] = d.MeanError, ["frontMaxError"] = d.MaxError, ["meanDensityError"] = d.MeanDensityError,
                    ["meanCompression"] = compression, ["penetrations"] = d.Final.Penetrations, ["healthy"] = Runner.Healthy(d.Final),
                });
                stdout.WriteLine($"        sweep {label}: {d.Particles} p., {cost:0.#} s/s, front {100 * d.MeanError:0.#}%, compression {100 * compression:0.###}%");
            }
            Plots.SpeedAgainstError(Path.Combine(outDir, "sweep-front.png"), "Dam break: cost against front error", "mean |Z - Z_MM| / Z_MM", front,
                Array.Empty<(double, double, string)>());
            Plots.SpeedAgainstError(Path.Combine(outDir, "sweep-density.png"), "Dam break: cost against compression", "mean max(rho/rho0 - 1, 0)", density,
                DensityReferences);

            var pareto = Plots.Pareto(front.Select(p => (p.cost, p.error, p.label)));
            yield return new CaseResult("sweep: dam break settings on the Pareto front", string.Join("; ", pareto.Select(p => p.label)), "", true)
                { Kind = CaseKind.Report, Data = { ["runs"] = rows } };
            yield return new CaseResult("Dfsph speed: 32,768-particle dam break at <= 0.1% compression",
                bestReference is { } b ? $"{b.cost:0} s/s at {100 * b.compression:0.###}%" : "no setting within 0.1%",
                $"<= {CpuDfsphCost} s/s (CPU DFSPH)", bestReference is { } r && r.cost <= CpuDfsphCost)
                { Kind = CaseKind.Target };
        }
    }
}
