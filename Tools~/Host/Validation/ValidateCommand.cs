using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Rill.Sph.Core;
using Rill.Sph.Host.Cli;

namespace Rill.Sph.Host.Validation
{
    /// <summary>
    /// `rill validate [--out DIR] [--small] [--sweep] [--convergence] [--scene-s FILE] [--only GROUP,...] [--device vulkan|cpu]
    /// [--compare-devices]`: the accuracy and robustness cases, a table, report.json and figures; --convergence adds the dam break
    /// from a/16 to a/64, --scene-s the reference dam break's row, --only runs the named groups of cases (Groups) and nothing
    /// else, --device the device they run on, --compare-devices a check of each case's first substep on the CPU device against
    /// Vulkan (DeviceAgreement).
    /// </summary>
    public static class ValidateCommand
    {
        /// <summary>Pass marks, each explained in Documentation~/accuracy.md.</summary>
        public const double TankProfileLimit = 0.10, TankDensityLimit = 0.01, TankRmsSpeedLimit = 0.01;
        public const double DamBreakFrontLimit = 0.10;
        public const double MomentumLimit = 1e-5;
        public static readonly float[] TankStiffnesses = { 100f, 300f, 1000f, 3000f };
        public const float DefaultTankStiffness = 1000f;

        public static int Run(Options options, TextWriter stdout)
        {
            string outDir = options.String("--out") ?? "out/validate";
            bool sweep = options.Flag("--sweep");
            bool convergence = options.Flag("--convergence");
            string reference = options.String("--scene-s");
            CaseSize size = options.Flag("--small") ? CaseSize.Small : CaseSize.Full;
            HashSet<string> only = OnlyGroups(options.String("--only"));
            string deviceName = options.String("--device") ?? "vulkan";
            bool compareDevices = options.Flag("--compare-devices");
            options.ThrowIfUnused();
            if (compareDevices && deviceName != "vulkan")
                throw new CommandLineException($"--compare-devices compares the CPU device with Vulkan; --device = '{deviceName}' must be vulkan with it");
            outDir = OutputFolder.Prepare(outDir).Path;

            using IComputeDevice device = Commands.OpenDevice(deviceName);
            using DeviceAgreement agreement = compareDevices ? new DeviceAgreement(Commands.OpenDevice("cpu"), stdout) : null;
            stdout.WriteLine($"device: {device.Name} ({Commands.DeviceType(device)}); {size.ToString().ToLowerInvariant()} cases" +
                             (compareDevices ? "; each case's first substep also on the CPU device" : ""));
            Runner.Agreement = agreement;
            try
            {
                return Validate(device, agreement, size, outDir, sweep, convergence, reference, only, stdout);
            }
            finally
            {
                Runner.Agreement = null;
            }
        }

        static int Validate(IComputeDevice device, DeviceAgreement agreement, CaseSize size, string outDir, bool sweep, bool convergence,
            string reference, HashSet<string> only, TextWriter stdout)
        {
            bool Runs(string group) => only == null || only.Contains(group);
            var results = new List<CaseResult>();
            void Add(CaseResult r)
            {
                results.Add(r);
                stdout.WriteLine($"  {r.Verdict,-6} {r.Case,-50} {r.Measured,-40} {r.Threshold}");
            }

            if (Runs("tank"))
            {
                var tanks = TankStiffnesses.Select(k => Cases.Tank(device, k == DefaultTankStiffness ? size : CaseSize.Small, k)).ToList();
                foreach (CaseResult r in TankRows(tanks.First(t => t.Stiffness == DefaultTankStiffness))) Add(r);
                Add(new CaseResult("tank: pressure error against stiffness (small)",
                    string.Join(", ", tanks.Select(t => $"k {t.Stiffness}: {100 * t.ProfileError:0}%")), "", true)
                    { Kind = CaseKind.Report, Data = { ["runs"] = tanks.Select(TankData).ToList() } });
                Plots.TankProfile(Path.Combine(outDir, "tank-profile.png"), tanks.First(t => t.Stiffness == DefaultTankStiffness));
                Plots.TankStiffness(Path.Combine(outDir, "tank-stiffness.png"), tanks);
            }

            if (Runs("dam-break"))
            {
                Cases.DamBreakResult dam = Cases.DamBreak(device, Cases.DamBreakScene(size));
                foreach (CaseResult r in DamBreakRows(dam)) Add(r);
                Plots.DamBreak(Path.Combine(outDir, "dam-break-front.png"), dam);
            }

            if (Runs("methods"))
                foreach (PressureMethod method in new[] { PressureMethod.Dfsph, PressureMethod.Wcsph })
                    foreach (CaseResult r in MethodRows(device, method, size)) Add(r);

            if (Runs("conservation"))
            {
                Add(MomentumRow(Cases.Momentum(device, size)));
                Cases.EnergyResult energy = Cases.Energy(device, size);
                Add(new CaseResult("conservation: energy, inviscid, reflecting walls", $"total x{1 + energy.RelativeDrift:0.##} in 1 s", "", true)
                    { Kind = CaseKind.Report, Data = { ["relativeDrift"] = energy.RelativeDrift } });
                Plots.Energy(Path.Combine(outDir, "energy.png"), energy);
                Cases.EnergyResult dfsphEnergy = Cases.Energy(device, size, PressureMethod.Dfsph);
                Add(new CaseResult("Dfsph energy: inviscid, reflecting walls", $"total x{1 + dfsphEnergy.RelativeDrift:0.####} in 1 s", "grows <= 1%",
                    dfsphEnergy.RelativeDrift <= 0.01) { Kind = CaseKind.Target, Data = { ["relativeDrift"] = dfsphEnergy.RelativeDrift } });
            }

            if (Runs("hard")) foreach (CaseResult r in HardCaseRows(device)) Add(r);
            if (Runs("colliders")) foreach (CaseResult r in ColliderCases.Rows(device, size)) Add(r);
            if (Runs("emitters")) foreach (CaseResult r in EmitterCases.Rows(device, size)) Add(r);
            if (Runs("walls")) foreach (CaseResult r in WallCases.Rows(device, size, convergence)) Add(r);
            if (reference != null)
                Add(WallCases.SceneS(device, reference));

            if (sweep)
                foreach (CaseResult r in Sweep.Run(device, outDir, stdout)) Add(r);
            if (agreement != null)
                foreach (CaseResult r in agreement.Rows(device.Name)) Add(r);

            Report.Write(Path.Combine(outDir, "report.json"), new Dictionary<string, object>
            {
                ["device"] = device.Name,
                ["size"] = size.ToString().ToLowerInvariant(),
                ["cases"] = results.Select(r => new Dictionary<string, object>
                {
                    ["case"] = r.Case, ["kind"] = r.Kind.ToString().ToLowerInvariant(), ["verdict"] = r.Verdict,
                    ["measured"] = r.Measured, ["threshold"] = r.Threshold, ["passed"] = r.Passed, ["data"] = r.Data,
                }).ToList(),
            });
            var checks = results.Where(r => r.Kind == CaseKind.Check).ToList();
            var targets = results.Where(r => r.Kind == CaseKind.Target).ToList();
            int failed = checks.Count(r => !r.Passed);
            stdout.WriteLine($"checks: {checks.Count - failed} passed, {failed} failed; accuracy targets: {targets.Count(r => r.Passed)} met, " +
                             $"{targets.Count(r => !r.Passed)} missed; wrote {Path.Combine(outDir, "report.json")} and figures");
            return failed == 0 ? 0 : 1;
        }

        /// <summary>The groups of cases --only may name, in the order validate runs them.</summary>
        public static readonly string[] Groups = { "tank", "dam-break", "methods", "conservation", "hard", "colliders", "emitters", "walls" };

        static HashSet<string> OnlyGroups(string list)
        {
            if (list == null) return null;
            var groups = new HashSet<string>(list.Split(','));
            foreach (string g in groups)
                if (Array.IndexOf(Groups, g) < 0)
                    throw new CommandLineException($"--only = '{list}': '{g}' is no group; the groups are {string.Join(", ", Groups)}");
            return groups;
        }

        public static Dictionary<string, object> TankData(Cases.TankResult t) => new Dictionary<string, object>
        {
            ["method"] = t.Method.ToString(), ["stiffness"] = t.Stiffness, ["height"] = t.Height, ["profileError"] = t.ProfileError, ["pressureSlope"] = t.PressureSlope,
            ["meanDensityError"] = t.MeanDensityError, ["residualSpeed"] = t.ResidualSpeed, ["rmsSpeed"] = t.RmsSpeed, ["wallSeconds"] = t.WallSeconds,
            ["profile"] = t.Profile.Select(p => new[] { p.depth, p.pressure, p.reference }).ToList(),
        };

        public static IEnumerable<CaseResult> TankRows(Cases.TankResult t)
        {
            bool healthy = Runner.Healthy(t.Final);
            yield return new CaseResult($"tank: pressure against rho0 g depth (k {t.Stiffness})",
                $"RMS {100 * t.ProfileError:0}% of rho0 g H, slope x{t.PressureSlope:0.00}",
                $"<= {100 * TankProfileLimit}%", t.ProfileError <= TankProfileLimit) { Kind = CaseKind.Target, Data = TankData(t) };
            yield return new CaseResult("tank: settles, no NaN, none outside", $"NaN {t.Final.NanCount}, outside {t.Final.OutsideCount}", "0, 0", healthy);
            yield return new CaseResult("tank: mean density error", $"{100 * t.MeanDensityError:0.###}%", $"<= {100 * TankDensityLimit}%",
                healthy && t.MeanDensityError <= TankDensityLimit);
            yield return new CaseResult($"tank: at rest after {t.SimulatedSeconds:0.#} s (RMS speed)",
                $"RMS {t.RmsSpeed:0.####} m/s, max {t.ResidualSpeed:0.###} m/s", $"RMS <= {TankRmsSpeedLimit} m/s",
                healthy && t.RmsSpeed <= TankRmsSpeedLimit);
        }

        public static IEnumerable<CaseResult> DamBreakRows(Cases.DamBreakResult d)
        {
            yield return new CaseResult("dam break: no NaN, none outside", $"NaN {d.Final.NanCount}, outside {d.Final.OutsideCount}", "0, 0", Runner.Healthy(d.Final));
            yield return DamBreakRow(d);
        }

        public static CaseResult DamBreakRow(Cases.DamBreakResult d) =>
            new CaseResult($"dam break: front against Martin & Moyce ({d.Particles} p.)",
                $"max {100 * d.MaxError:0.#}%, mean {100 * d.MeanError:0.#}%", $"max <= {100 * DamBreakFrontLimit}%",
                d.MaxError <= DamBreakFrontLimit)
            { Kind = CaseKind.Target, Data = DamBreakData(d) };

        static Dictionary<string, object> DamBreakData(Cases.DamBreakResult d) => new Dictionary<string, object>
        {
            ["particles"] = d.Particles, ["maxError"] = d.MaxError, ["meanError"] = d.MeanError, ["wallSeconds"] = d.WallSeconds,
            ["simulatedSeconds"] = d.SimulatedSeconds, ["meanDensityError"] = d.MeanDensityError,
            ["meanCompression"] = d.Final.MeanCompression, ["penetrations"] = d.Final.Penetrations, ["sprayContacts"] = d.Final.SprayContacts,
            ["compared"] = d.Compared.Select(c => new[] { c.T, c.measured, c.simulated }).ToList(),
        };

        /// <summary>
        /// The incompressible and weakly compressible methods on the tank and the dam break: reported as targets
        /// (issue 7's: DFSPH mean compression <= 0.1 %, pressure slope within 5 % of rho0 g, the front within 5 %
        /// of Martin &amp; Moyce on average, no penetration), with the penetrations and spray contacts they had. Issue 18
        /// holds the default method's slope to 2 % (TankSlopeLimit).
        /// </summary>
        public static IEnumerable<CaseResult> MethodRows(IComputeDevice device, PressureMethod method, CaseSize size)
        {
            string name = method.ToString();
            Cases.TankResult tank = Cases.Tank(device, CaseSize.Small, 0, method: method);
            double slopeLimit = TankSlopeLimit(method);
            yield return new CaseResult($"{name} tank: pressure slope, compression, penetrations",
                $"slope x{tank.PressureSlope:0.000}, compression {100 * tank.Final.MeanCompression:0.###}%, RMS {tank.RmsSpeed:0.###} m/s, pen. {tank.Final.Penetrations}",
                $"slope {1 - slopeLimit:0.00}..{1 + slopeLimit:0.00}, <= 0.1%, 0",
                Math.Abs(tank.PressureSlope - 1) <= slopeLimit && tank.Final.MeanCompression <= 0.001 && tank.Final.Penetrations == 0)
                { Kind = CaseKind.Target, Data = TankData(tank) };

            Cases.DamBreakResult dam = Cases.DamBreak(device, Cases.DamBreakScene(size, method: method));
            yield return new CaseResult($"{name} dam break: front against Martin & Moyce ({dam.Particles} p.)",
                $"mean {100 * dam.MeanError:0.#}%, max {100 * dam.MaxError:0.#}%, pen. {dam.Final.Penetrations}, spray {dam.Final.SprayContacts}",
                "mean <= 5%, max <= 10%, 0 pen.", dam.MeanError <= 0.05 && dam.MaxError <= 0.10 && dam.Final.Penetrations == 0)
            { Kind = CaseKind.Target, Data = DamBreakData(dam) };
            yield return new CaseResult($"{name} dam break: no NaN, none outside", $"NaN {dam.Final.NanCount}, outside {dam.Final.OutsideCount}", "0, 0", Runner.Healthy(dam.Final));
        }

        /// <summary>How far the tank's pressure slope may be from rho0 g: 2 % for Dfsph (issue 18), 5 % for Wcsph (issue 7).</summary>
        public static double TankSlopeLimit(PressureMethod method) => method == PressureMethod.Dfsph ? 0.02 : 0.05;

        public static CaseResult MomentumRow((double drift, double scale, bool reachedWall) m) =>
            new CaseResult("conservation: momentum, free blob, 500 steps", $"|dP| = {m.drift / m.scale:E2} sum m|v|", $"<= {MomentumLimit:E0}",
                !m.reachedWall && m.drift <= MomentumLimit * m.scale) { Data = { ["drift"] = m.drift, ["scale"] = m.scale } };

        public static IEnumerable<CaseResult> HardCaseRows(IComputeDevice device)
        {
            foreach (var (name, scene, duration, speedScale) in HardCases.All())
            {
                HardCases.Outcome plain = HardCases.Run(device, name, scene.Clone(), duration, speedScale, adaptive: false);
                HardCases.Outcome guarded = HardCases.Run(device, name, scene.Clone(), duration, speedScale, adaptive: true);
                bool rescued = !plain.Calm && guarded.Calm;
                yield return new CaseResult("hard: " + name,
                    (plain.Finished ? (plain.Calm ? "fixed: calm" : "fixed: wild") : "fixed: refused") + ", " +
                    (guarded.Calm ? "adaptive: calm" : guarded.Healthy ? "adaptive: wild" : "adaptive: FAILS") + (rescued ? " (rescued)" : ""),
                    "no NaN, none outside, or refused", plain.Healthy && guarded.Healthy)
                {
                    Data = { ["fixedStep"] = plain.Summary, ["adaptiveStep"] = guarded.Summary, ["rescued"] = rescued },
                };

                // The same scene with Dfsph (Water's settings at the scene's spacing), judged as issue 7 asks:
                // calm (no speed beyond ten times what the scene explains) and no penetration. A target for now.
                FluidScene incompressible = scene.Clone();
                FluidSettings water = FluidSettings.Water(scene.Settings.ParticleSpacing);
                water.Gravity = scene.Settings.Gravity;
                incompressible.Settings = water;
                HardCases.Outcome dfsph = HardCases.Run(device, name, incompressible, duration, speedScale, adaptive: true);
                yield return new CaseResult("Dfsph hard: " + name, dfsph.Summary + $", pen. {dfsph.Final.Penetrations}",
                    "calm, 0 pen., or refused", dfsph.Rejected != null || (dfsph.Calm && dfsph.Final.Penetrations == 0))
                {
                    Kind = CaseKind.Target,
                    Data = { ["adaptiveStep"] = dfsph.Summary, ["penetrations"] = dfsph.Final.Penetrations },
                };
            }
        }
    }
}
