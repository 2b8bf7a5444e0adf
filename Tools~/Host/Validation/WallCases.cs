using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Numerics;
using Rill.Sph.Core;

namespace Rill.Sph.Host.Validation
{
    /// <summary>
    /// Issue 18's cases: walls that hold, solves that converge, rest from the first frame, the same physics at every h
    /// the format accepts, bodies at rest, and the dam-break front against the right references (Documentation~/accuracy.md).
    /// </summary>
    public static class WallCases
    {
        const double G = 9.81;

        // ---------------------------------------------------------------- a deep pool from rest

        public sealed class PoolResult
        {
            public int Particles;
            public double RmsAtEnd, MaxSpeedAtEnd, FirstCalm = double.NaN, WorstCompression, DensityIterations, WallSeconds;
            public long Catches;
            public readonly List<(double t, double rms)> Series = new List<(double, double)>();
        }

        /// <summary>A pool 1.5 m deep at 5 cm spacing from its lattice, the defaults: RMS speed over time, compression recomputed after each look.</summary>
        public static PoolResult Pool(IComputeDevice device, float width = 0.5f, float depth = 1.5f, double duration = 3.0)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(width, depth + 0.5f, width)), Jitter = 0, Settings = FluidSettings.Water(0.05f) };
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(width, depth, width))));
            using var solver = Runner.Open(device, scene);
            var result = new PoolResult { Particles = solver.ParticleCount };
            FluidSettings settings = solver.Settings;
            result.WallSeconds = Runner.Run(device, solver, duration, 0.1, (t, state) =>
            {
                double rms = Math.Sqrt(state.Velocities.Average(v => (double)(v.X * v.X + v.Y * v.Y + v.Z * v.Z)));
                result.Series.Add((t, rms));
                if (t > 0 && rms < PoolRmsLimit && double.IsNaN(result.FirstCalm)) result.FirstCalm = t;
                double[] rho = RecomputedDensity.Of(state, settings, scene.Container, walls: true);
                result.WorstCompression = Math.Max(result.WorstCompression, RecomputedDensity.MeanCompression(rho, settings.RestDensity));
                result.RmsAtEnd = rms;
                result.MaxSpeedAtEnd = state.Velocities.Max(v => Math.Sqrt(v.X * v.X + v.Y * v.Y + v.Z * v.Z));
                return Runner.Healthy(FluidDiagnostics.Measure(state, settings, scene.Container));
            });
            var (pen, spray) = solver.ClampCatches;
            result.Catches = pen + spray;
            result.DensityIterations = solver.MeanIterations.density;
            return result;
        }

        public const double PoolRmsLimit = 0.05, CompressionLimit = 0.001;

        // ---------------------------------------------------------------- dam breaks: the front by the fluid's own density

        public sealed class FrontResult
        {
            public string Name;
            public int Particles;
            public double Ratio, Spacing, WallSeconds, MeanDensityIterations, MeanDivergenceIterations, WorstCompression;
            public long Steps, Catches;
            public readonly List<(double T, double Z)> Front = new List<(double, double)>();

            /// <summary>(sim - Martin &amp; Moyce) / Martin &amp; Moyce at their points up to T = 3: most ahead, most behind.</summary>
            public (double ahead, double behind) AgainstMartinMoyce() => FrontCurve.AgainstMartinMoyce(Front);

            /// <summary>
            /// Against the band of the two experiments (issue 18, item 7): at Martin &amp; Moyce's points up to T = 3, how far
            /// the front runs ahead of the further of Martin &amp; Moyce and Koshizuka &amp; Oka (interpolated), as a share of it;
            /// the experiments themselves differ by up to 9 % there.
            /// </summary>
            public double AheadOfTheExperiments()
            {
                return Experiments.MartinMoyce.Where(p => p.T <= 3).Select(p =>
                {
                    double upper = Math.Max(p.Z, FrontCurve.At(Experiments.KoshizukaOka, p.T));
                    return (FrontCurve.At(Front, p.T) - upper) / upper;
                }).Max();
            }
        }

        /// <summary>
        /// The idealised dam break: a column a wide and 2a high released at once in a tank 5a long between slip walls
        /// (the mirrors), a given number of spacings deep, the defaults otherwise. The front is the furthest particle whose
        /// own fluid density (recomputed, images left out) is above rho0 / 2: a film on the floor reads half its density
        /// from its mirror images and must not count.
        /// </summary>
        public static FrontResult DamBreak(IComputeDevice device, string name, float a, int perColumn, int deep, float ratio,
            double untilT = 3.0, float viscosity = 0.01f, bool recordCompression = false)
        {
            float s = a / perColumn;
            FluidSettings settings = FluidSettings.Water(s);
            settings.SmoothingRadius = ratio * s;
            settings.Viscosity = viscosity;
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(5 * a, 2.5f * a, deep * s)), Settings = settings, Jitter = 0 };
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(a, 2 * a, deep * s))));
            double timeScale = Math.Sqrt(2 * G / a);
            using var solver = Runner.Open(device, scene, "walls: " + name);
            var result = new FrontResult { Name = name, Particles = solver.ParticleCount, Ratio = ratio, Spacing = s };
            result.WallSeconds = Runner.Run(device, solver, untilT / timeScale, 0.1 / timeScale, (t, state) =>
            {
                double[] own = RecomputedDensity.Of(state, settings, scene.Container, walls: false);
                double front = 0;
                for (int i = 0; i < state.Count; i++)
                    if (t == 0 || own[i] > 0.5 * settings.RestDensity)
                        front = Math.Max(front, state.Positions[i].X);
                result.Front.Add((t * timeScale, front / a));
                if (recordCompression)
                    result.WorstCompression = Math.Max(result.WorstCompression,
                        RecomputedDensity.MeanCompression(RecomputedDensity.Of(state, settings, scene.Container, walls: true), settings.RestDensity));
                return Runner.Healthy(FluidDiagnostics.Measure(state, settings, scene.Container));
            });
            result.Steps = solver.StepCount;
            (result.MeanDensityIterations, result.MeanDivergenceIterations, _) = solver.MeanIterations;
            var (pen, spray) = solver.ClampCatches;
            result.Catches = pen + spray;
            return result;
        }

        /// <summary>Largest |Z_a(T) / Z_b(T) - 1| over T in [0.5, 3] in steps of 0.1.</summary>
        public static double FrontGap(IReadOnlyList<(double T, double Z)> a, IReadOnlyList<(double T, double Z)> b)
        {
            double worst = 0;
            for (double T = 0.5; T <= 3.0 + 1e-9; T += 0.1)
                worst = Math.Max(worst, Math.Abs(FrontCurve.At(a, T) / FrontCurve.At(b, T) - 1));
            return worst;
        }

        public static readonly float[] SmoothingRatios = { 1.5f, 2f, 2.5f, 3f };
        public const double AheadLimit = 0.15, BehindLimit = 0.05, ConvergedLimit = 0.03;

        // ---------------------------------------------------------------- scene S

        /// <summary>
        /// The reference dam break (Tools~/Scenes/reference-dam-break-32k.json) to its duration: the mean compression
        /// recomputed from the positions after the step, walls included, at every look (every 0.01 s), the iterations
        /// per step, and wall seconds per simulated second.
        /// </summary>
        public static CaseResult SceneS(IComputeDevice device, string path)
        {
            Cli.SceneFile.Loaded loaded = Cli.SceneFile.Load(path);
            FluidScene scene = loaded.Scene;
            using var solver = Runner.Open(device, scene);
            FluidSettings settings = solver.Settings;
            double worst = 0;
            double wall = Runner.Run(device, solver, loaded.Duration, 0.01, (t, state) =>
            {
                if (t > 0)
                    worst = Math.Max(worst, RecomputedDensity.MeanCompression(RecomputedDensity.Of(state, settings, scene.Container, walls: true), settings.RestDensity));
                return Runner.Healthy(FluidDiagnostics.Measure(state, settings, scene.Container));
            });
            var (density, divergence, atLimit) = solver.MeanIterations;
            var (pen, spray) = solver.ClampCatches;
            double perSecond = wall / solver.SimulatedTime;
            return new CaseResult($"scene S ({solver.ParticleCount} p., {loaded.Duration} s)",
                $"compression <= {100 * worst:0.###}% at every look; {density:0.0}+{divergence:0.0} it./step ({atLimit} at the limit); {perSecond:0} wall s per sim. s; {pen + spray} caught",
                "<= 0.1%, <= 10 it./step, 0 caught", worst <= CompressionLimit && density <= 10 && pen + spray == 0)
            {
                Kind = CaseKind.Target,
                Data = { ["worstCompression"] = worst, ["densityIterations"] = density, ["divergenceIterations"] = divergence, ["wallSecondsPerSimulatedSecond"] = perSecond,
                    ["steps"] = solver.StepCount, ["catches"] = pen + spray },
            };
        }

        // ---------------------------------------------------------------- rows

        public static IEnumerable<CaseResult> Rows(IComputeDevice device, CaseSize size, bool convergence)
        {
            PoolResult pool = size == CaseSize.Full ? Pool(device) : Pool(device, 0.3f, 0.6f, 1.0);
            yield return new CaseResult($"pool from rest ({pool.Particles} p., {(size == CaseSize.Full ? "1.5 m deep, 3 s" : "0.6 m deep, 1 s")})",
                $"RMS {pool.RmsAtEnd:0.####} m/s at the end (below {PoolRmsLimit} from {pool.FirstCalm:0.0} s), max {pool.MaxSpeedAtEnd:0.###}; compression <= {100 * pool.WorstCompression:0.###}%; {pool.DensityIterations:0.0} it./step; {pool.Catches} caught",
                $"RMS < {PoolRmsLimit} m/s, <= {100 * CompressionLimit}%, 0 caught",
                pool.RmsAtEnd < PoolRmsLimit && pool.WorstCompression <= CompressionLimit && pool.Catches == 0)
            {
                Kind = CaseKind.Target,
                Data = { ["particles"] = pool.Particles, ["rms"] = pool.Series.Select(p => new[] { p.t, p.rms }).ToList(), ["worstCompression"] = pool.WorstCompression,
                    ["densityIterations"] = pool.DensityIterations, ["catches"] = pool.Catches, ["wallSeconds"] = pool.WallSeconds },
            };

            // The dam break the format's h range must agree on: a = 0.1 m, 8 spacings deep, a/20 (a/12 when small).
            foreach (float ratio in SmoothingRatios)
            {
                FrontResult f = DamBreak(device, $"h = {ratio} s", 0.1f, size == CaseSize.Full ? 20 : 12, 8, ratio);
                var (ahead, behind) = f.AgainstMartinMoyce();
                double band = f.AheadOfTheExperiments();
                yield return new CaseResult($"dam break at h = {ratio} s ({f.Particles} p.): front against Martin & Moyce",
                    $"ahead {100 * ahead:0.#}% at most (of the experiments' band {100 * band:0.#}%), behind {100 * Math.Max(behind, 0):0.#}% at most; {f.Catches} caught; {f.MeanDensityIterations:0.0}+{f.MeanDivergenceIterations:0.0} it./step",
                    $"ahead <= {100 * AheadLimit}%, behind <= {100 * BehindLimit}%, 0 caught",
                    ahead <= AheadLimit && behind <= BehindLimit && f.Catches == 0)
                {
                    Kind = CaseKind.Target,
                    Data = { ["ratio"] = ratio, ["particles"] = f.Particles, ["ahead"] = ahead, ["aheadOfTheExperiments"] = band, ["behind"] = behind, ["catches"] = f.Catches,
                        ["front"] = f.Front.Select(p => new[] { p.T, p.Z }).ToList(), ["wallSeconds"] = f.WallSeconds, ["steps"] = f.Steps },
                };
            }

            // A heavy box let go at its Archimedes draught: it must sink and come to rest on the floor within 1 s (the
            // box-container contact, BodyContact), with no fluid caught in it.
            ColliderCases.Floating heavy = ColliderCases.Float(device, 2000, 1.0);
            yield return new CaseResult("heavy box (2000 kg/m^3) at rest on the floor within 1 s",
                $"bottom {1000 * heavy.BottomAboveFloor:0.#} mm above the floor, speed {heavy.FinalSpeed:0.####} m/s at 1 s",
                "speed < 0.01 m/s, within a spacing of the floor", heavy.FinalSpeed < 0.01 && heavy.BottomAboveFloor <= 0.01)
            {
                Kind = CaseKind.Target,
                Data = { ["bottomAboveFloor"] = heavy.BottomAboveFloor, ["finalSpeed"] = heavy.FinalSpeed, ["particles"] = heavy.Particles },
            };

            if (!convergence) yield break;
            // The idealised dam break from a/16 to a/64, 4 spacings deep between mirrors (a 2-D flow): converged at a/32
            // within 3 % of a/64, and each refinement moving the front less than the one before.
            var runs = new[] { 16, 32, 64 }.Select(n => DamBreak(device, $"a/{n}", 0.1f, n, 4, 2f)).ToList();
            double coarse = FrontGap(runs[0].Front, runs[2].Front), fine = FrontGap(runs[1].Front, runs[2].Front), step = FrontGap(runs[0].Front, runs[1].Front);
            yield return new CaseResult("dam break converges: a/16, a/32 against a/64 (4 spacings deep, slip walls)",
                $"a/32 within {100 * fine:0.#}% of a/64, a/16 within {100 * coarse:0.#}% ({string.Join(", ", runs.Select(r => $"{r.Name}: {r.Particles} p., {r.Catches} caught, {r.WallSeconds:0} s"))})",
                $"a/32 within {100 * ConvergedLimit}%, |a/16 - a/32| > |a/32 - a/64|", fine <= ConvergedLimit && step > fine && runs.All(r => r.Catches == 0))
            {
                Kind = CaseKind.Target,
                Data = { ["runs"] = runs.Select(r => new Dictionary<string, object> { ["name"] = r.Name, ["particles"] = r.Particles, ["catches"] = r.Catches,
                    ["front"] = r.Front.Select(p => new[] { p.T, p.Z }).ToList(), ["wallSeconds"] = r.WallSeconds }).ToList() },
            };

            // The same scene run by SPlisHSPlasH DFSPH at the same resolution (PeerFronts, its 2-D mode against Rill's slab
            // between mirrors), and both against Martin & Moyce: which part of the front's lead is the model's.
            double peer32 = FrontGap(runs[1].Front, PeerFronts.SplishSplashA32), peer64 = FrontGap(runs[2].Front, PeerFronts.SplishSplashA64);
            double rillAhead = runs[1].AgainstMartinMoyce().ahead, peerAhead = FrontCurve.AgainstMartinMoyce(PeerFronts.SplishSplashA32).ahead;
            // Where the lead is made: how far each front moves from T = 2 to 3, after the peer's column has packed to rho0.
            double Late(IReadOnlyList<(double T, double Z)> front) => FrontCurve.At(front, 3) - FrontCurve.At(front, 2);
            double rillLate = Late(runs[1].Front), peerLate = Late(PeerFronts.SplishSplashA32), experimentLate = Late(Experiments.MartinMoyce);
            yield return new CaseResult("dam break a/32 against SPlisHSPlasH 2.16 DFSPH at a/32 (2-D, its own set-up)",
                $"within {100 * peer32:0.#}% of it (a/64: {100 * peer64:0.#}%); ahead of Martin & Moyce by {100 * rillAhead:0.#}% at most, SPlisHSPlasH by {100 * peerAhead:0.#}%; " +
                $"from T = 2 to 3 the front moves {rillLate:0.00} a, SPlisHSPlasH's {peerLate:0.00}, Martin & Moyce's {experimentLate:0.00}",
                $"within {100 * ConvergedLimit}%", peer32 <= ConvergedLimit)
            {
                Kind = CaseKind.Target,
                Data = { ["gapA32"] = peer32, ["gapA64"] = peer64, ["aheadOfMartinMoyce"] = rillAhead, ["peerAheadOfMartinMoyce"] = peerAhead,
                    ["lateAdvance"] = rillLate, ["peerLateAdvance"] = peerLate, ["martinMoyceLateAdvance"] = experimentLate },
            };
        }
    }
}
