using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Numerics;
using Rill.Sph.Core;

namespace Rill.Sph.Host.Validation
{
    /// <summary>
    /// validate --compare-devices: the first substep of every case's scene on the case's device and on the CPU device
    /// (BurstComputeDevice), each from a fresh solver, compared particle by particle. Issue 19 asks for 1e-5 after one
    /// step; the differences measure relative to the scale of each quantity: positions in h, velocities in the largest
    /// speed (or g dt, for fluid starting at rest), pressures in the largest pressure (or rho0 g h), densities in rho0.
    /// </summary>
    public sealed class DeviceAgreement : IDisposable
    {
        public const double Limit = 1e-5;

        /// <summary>The most substeps an empty scene is stepped to its first particles.</summary>
        public const int FirstParticlesWithin = 1000;

        public sealed class Comparison
        {
            public string Case;
            public int Particles;
            public PressureMethod Method;
            public double Position, Velocity, Pressure, Density;
            /// <summary>Each device's iterations of the substep's solves (density + divergence), where the method iterates.</summary>
            public string Iterations;
            /// <summary>The substep compared: the first, or in a scene that starts empty the first with particles.</summary>
            public int Substep;
            public string Problem;

            public double Worst => Problem != null ? double.PositiveInfinity : Math.Max(Math.Max(Position, Velocity), Math.Max(Pressure, Density));
        }

        readonly IComputeDevice cpu;
        readonly TextWriter log;
        public readonly List<Comparison> Comparisons = new List<Comparison>();

        /// <summary>Compares on cpu, and writes each comparison to log as it is made (the rows come at the end).</summary>
        public DeviceAgreement(IComputeDevice cpu, TextWriter log)
        {
            this.cpu = cpu;
            this.log = log;
        }

        public void Compare(IComputeDevice device, FluidScene scene, string caseName)
        {
            Comparison c = Measure(device, scene, caseName);
            Comparisons.Add(c);
            log.WriteLine($"         devices: {caseName}: {Describe(c)}");
        }

        Comparison Measure(IComputeDevice device, FluidScene scene, string caseName)
        {
            FluidSettings settings = scene.Settings;
            var c = new Comparison { Case = caseName, Method = settings.Method };
            // A scene that starts empty (a nozzle) is compared at its first substep with particles.
            ParticleState expected, actual;
            int substeps = 0;
            using (var reference = new FluidSolver(device, scene.Clone()))
            {
                do
                {
                    reference.Step(1);
                    substeps++;
                    expected = reference.ReadState();
                } while (expected.Count == 0 && substeps < FirstParticlesWithin);
                c.Iterations = $"{reference.LastIterations.Density}+{reference.LastIterations.Divergence}";
            }
            using (var candidate = new FluidSolver(cpu, scene.Clone()))
            {
                candidate.Step(substeps);
                actual = candidate.ReadState();
                string iterations = $"{candidate.LastIterations.Density}+{candidate.LastIterations.Divergence}";
                if (iterations != c.Iterations) c.Iterations += " against " + iterations;
            }
            c.Substep = substeps;
            c.Particles = expected.Count;
            if (actual.Count != expected.Count || !actual.Ids.SequenceEqual(expected.Ids))
            {
                c.Problem = $"{actual.Count} particles on the CPU device against {expected.Count}";
                return c;
            }

            float h = settings.SmoothingRadius, rho0 = settings.RestDensity;
            double g = settings.Gravity.Length();
            // Scales that are never zero: a scene may start empty (a nozzle) and without gravity at rest (a piston), and then
            // one spacing per step is the speed that matters, rho0 times its square the pressure.
            double dt = settings.TimeStep, unitSpeed = h / dt;
            double speed = Math.Max(expected.Velocities.Select(v => (double)Xyz(v).Length()).DefaultIfEmpty(0).Max(), g * dt);
            double pressure = Math.Max(expected.Pressures.Select(p => (double)Math.Abs(p)).DefaultIfEmpty(0).Max(), rho0 * g * h);
            if (speed == 0) speed = unitSpeed;
            if (pressure == 0) pressure = rho0 * unitSpeed * unitSpeed;
            for (int i = 0; i < expected.Count; i++)
            {
                c.Position = Math.Max(c.Position, (Xyz(actual.Positions[i]) - Xyz(expected.Positions[i])).Length() / h);
                c.Velocity = Math.Max(c.Velocity, (Xyz(actual.Velocities[i]) - Xyz(expected.Velocities[i])).Length() / speed);
                c.Pressure = Math.Max(c.Pressure, Math.Abs(actual.Pressures[i] - expected.Pressures[i]) / pressure);
                c.Density = Math.Max(c.Density, Math.Abs(actual.Densities[i] - expected.Densities[i]) / rho0);
            }
            // A NaN on either side compares as no difference above; it must not pass.
            if (double.IsNaN(c.Position + c.Velocity + c.Pressure + c.Density) ||
                expected.Positions.Concat(actual.Positions).Any(p => float.IsNaN(p.X + p.Y + p.Z)))
                c.Problem = "NaN";
            return c;
        }

        static string Describe(Comparison c) => c.Problem ??
            $"x {c.Position:E1} h, v {c.Velocity:E1}, p {c.Pressure:E1}, rho {c.Density:E1} ({c.Method}, {c.Particles} p., it. {c.Iterations}{(c.Substep > 1 ? $", substep {c.Substep}" : "")})";

        /// <summary>
        /// One row for each case that opened solvers, its worst comparison: a target, each quantity within Limit. A target
        /// and not a check, because rounding decides the last digits: 7 of the 50 kernels differ from Vulkan's by 1e-7 to
        /// 1e-5 (CpuDeviceTests), and a pressure, which measures the small excess of a density over rho0, magnifies that.
        /// </summary>
        public IEnumerable<CaseResult> Rows(string deviceName)
        {
            foreach (IGrouping<string, Comparison> group in Comparisons.GroupBy(c => c.Case))
            {
                Comparison worst = group.OrderByDescending(c => c.Worst).First();
                yield return new CaseResult($"devices: {group.Key}, first substep, CPU against {deviceName} ({group.Count()} scenes)",
                    Describe(worst), $"each <= {Limit:E0}", worst.Worst <= Limit)
                {
                    // A different particle count or a NaN is no rounding: that fails validate.
                    Kind = worst.Problem != null ? CaseKind.Check : CaseKind.Target,
                    Data =
                    {
                        ["scenes"] = group.Select(c => new Dictionary<string, object>
                        {
                            ["method"] = c.Method.ToString(), ["particles"] = c.Particles, ["position"] = c.Position, ["velocity"] = c.Velocity,
                            ["pressure"] = c.Pressure, ["density"] = c.Density, ["iterations"] = c.Iterations, ["substep"] = c.Substep, ["problem"] = c.Problem,
                        }).ToList(),
                    },
                };
            }
        }

        static Vector3 Xyz(Vector4 v) => new Vector3(v.X, v.Y, v.Z);

        public void Dispose() => cpu.Dispose();
    }
}
