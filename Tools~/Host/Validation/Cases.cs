using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using Rill.Sph.Core;

namespace Rill.Sph.Host.Validation
{
    /// <summary>The validation cases of Documentation~/accuracy.md.</summary>
    public static class Cases
    {
        const float G = 9.81f;

        static FluidSettings Water(float spacing, float stiffness, float viscosity, float timeStep) => new FluidSettings
        {
            Method = PressureMethod.Muller2003,
            AdaptiveTimeStep = false,
            ParticleSpacing = spacing,
            SmoothingRadius = 1.7f * spacing,
            Stiffness = stiffness,
            Viscosity = viscosity,
            TimeStep = timeStep,
        };

        /// <summary>Water at this spacing with an incompressible or weakly compressible method: h = 2 spacing, the clock on.</summary>
        public static FluidSettings Water(PressureMethod method, float spacing, float viscosity)
        {
            FluidSettings water = FluidSettings.Water(spacing);
            water.Method = method;
            water.Viscosity = viscosity;
            water.TimeStep = 5e-3f;
            return water;
        }

        // ---------------------------------------------------------------- hydrostatic tank

        public sealed class TankResult
        {
            public float Stiffness;
            public PressureMethod Method;
            public double Height, ProfileError, PressureSlope, MeanDensityError, ResidualSpeed, RmsSpeed, WallSeconds, SimulatedSeconds;
            public readonly List<(double depth, double pressure, double reference)> Profile = new List<(double, double, double)>();
            public FluidDiagnostics Final;
        }

        /// <summary>
        /// A column at rest, settled: pressure k (rho - rho0) against rho0 g depth, in ten depth bins of
        /// the particles at least h from every wall, as an RMS share of rho0 g H.
        /// </summary>
        public static TankResult Tank(IComputeDevice device, CaseSize size, float stiffness, float spacing = 0,
            PressureMethod method = PressureMethod.Muller2003)
        {
            float s = spacing > 0 ? spacing : size == CaseSize.Small ? 0.02f : 0.01f;
            const float width = 0.2f, height = 0.3f;
            FluidSettings settings;
            if (method == PressureMethod.Muller2003)
            {
                // Viscosity only speeds the settling; the state at rest does not depend on it.
                settings = Water(s, stiffness, 50f, 0);
                settings.TimeStep = (float)Math.Min(4e-4 * s / 0.02, 0.8 * settings.StableTimeStep);
            }
            else
            {
                // As for Muller2003, viscosity only damps the sloshing that the settling of the free surface
                // starts (at water's viscosity it lasts for seconds); 20 Pa s keeps the clock's viscous limit
                // (10 ms) above its 5 ms cap.
                settings = Water(method, s, 20f);
            }
            // The settled packing decides how much pressure Müller's force needs to carry the column,
            // so the run must be repeatable: the bitonic sort's order does not depend on timing.
            settings.Sort = NeighbourSort.Bitonic;
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(width, 1.5f * height, width)), Settings = settings };
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(width, height, width))));

            var result = new TankResult { Stiffness = stiffness, Method = method };
            using var solver = Runner.Open(device, scene);
            ParticleState last = null;
            double duration = size == CaseSize.Small ? 1.5 : 2.5;
            result.WallSeconds = Runner.Run(device, solver, duration, duration, (t, state) => { last = state; return true; });
            result.SimulatedSeconds = solver.SimulatedTime;
            result.Final = FluidDiagnostics.Measure(last, settings, scene.Container);

            // Ten height bins of the particles at least h from every wall; a straight line p = a + b y
            // through them gives the slope (-b / rho0 g, 1 for exact hydrostatics) and the free surface
            // (where p = 0), so spray or particles clinging to a wall above the surface do not matter.
            float h = settings.SmoothingRadius, rho0 = settings.RestDensity;
            const int bins = 10;
            var pressures = new double[bins];
            var heights = new double[bins];
            var counts = new int[bins];
            for (int i = 0; i < last.Count; i++)
            {
                Vector4 p = last.Positions[i];
                if (p.X < h || p.X > width - h || p.Z < h || p.Z > width - h || p.Y < h || p.Y > height) continue;
                int bin = (int)Math.Clamp((p.Y - h) / (height - h) * bins, 0, bins - 1);
                pressures[bin] += last.Pressures[i];
                heights[bin] += p.Y;
                counts[bin]++;
            }
            var points = Enumerable.Range(0, bins).Where(b => counts[b] > 0)
                .Select(b => (y: heights[b] / counts[b], p: pressures[b] / counts[b])).ToList();
            double meanY = points.Average(q => q.y), meanP = points.Average(q => q.p);
            double slope = points.Sum(q => (q.y - meanY) * (q.p - meanP)) / points.Sum(q => (q.y - meanY) * (q.y - meanY));
            double surface = meanY - meanP / slope;
            result.PressureSlope = -slope / (rho0 * G);
            result.Height = surface;

            double squared = 0;
            foreach (var (y, p) in points.Where(q => q.y < surface))
            {
                double reference = rho0 * G * (surface - y);
                result.Profile.Add((surface - y, p, reference));
                squared += Math.Pow((p - reference) / (rho0 * G * surface), 2);
            }
            // Fewer than three bins below the fitted surface means the column did not settle into a profile.
            result.ProfileError = result.Profile.Count >= 3 ? Math.Sqrt(squared / result.Profile.Count) : double.PositiveInfinity;
            result.MeanDensityError = result.Final.MeanDensityError;
            result.ResidualSpeed = result.Final.MaxSpeed;
            result.RmsSpeed = Math.Sqrt(2 * result.Final.KineticEnergy / (last.Count * settings.ParticleMass));
            return result;
        }

        // ---------------------------------------------------------------- dam break

        public sealed class DamBreakResult
        {
            public int Particles;
            public double ColumnWidth, MeanError, MaxError, MeanDensityError, WallSeconds, SimulatedSeconds;
            public readonly List<(double T, double Z)> Front = new List<(double, double)>();
            public readonly List<(double T, double measured, double simulated)> Compared = new List<(double, double, double)>();
            public FluidDiagnostics Final;
        }

        public static FluidScene DamBreakScene(CaseSize size, float spacing = 0, float stiffness = 1000f, float timeStep = 0, int depthInSpacings = 0,
            PressureMethod method = PressureMethod.Muller2003)
        {
            const float a = 0.2f;
            float s = spacing > 0 ? spacing : size == CaseSize.Small ? a / 16 : a / 40;
            float depth = (depthInSpacings > 0 ? depthInSpacings : size == CaseSize.Small ? 4 : 6) * s;
            FluidSettings settings;
            if (method == PressureMethod.Muller2003)
            {
                settings = Water(s, stiffness, 10f, 0);
                settings.TimeStep = timeStep > 0 ? timeStep : (float)(0.25 * settings.SmoothingRadius / (settings.SoundSpeed + 2 * Math.Sqrt(2 * G * 2 * a)));
            }
            else
            {
                settings = Water(method, s, 0.01f);
            }
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(5 * a, 2.5f * a, depth)), Settings = settings };
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(a, 2 * a, depth))));
            return scene;
        }

        /// <summary>
        /// A square column (width a, height 2a) collapsing in a tank 5a long, nearly 2-D (a few particles
        /// deep between slip walls). The front is the furthest particle of the fluid body (density above
        /// rho0 / 2, so lone spray does not count); its Z = x / a is compared with Martin &amp; Moyce 1952
        /// at their points with T = t sqrt(2 g / a) up to 3.
        /// </summary>
        public static DamBreakResult DamBreak(IComputeDevice device, FluidScene scene, double untilT = 3.0)
        {
            float a = scene.Blocks[0].Bounds.Size.X;
            double timeScale = Math.Sqrt(2 * G / a);
            var result = new DamBreakResult { ColumnWidth = a };
            using var solver = Runner.Open(device, scene);
            result.Particles = solver.ParticleCount;
            FluidSettings settings = solver.Settings;
            ParticleState last = null;
            result.WallSeconds = Runner.Run(device, solver, untilT / timeScale, 0.05 / timeScale, (t, state) =>
            {
                last = state;
                double front = 0;
                for (int i = 0; i < state.Count; i++)
                    if (state.Densities[i] > 0.5f * settings.RestDensity || t == 0)
                        front = Math.Max(front, state.Positions[i].X);
                result.Front.Add((t * timeScale, front / a));
                return true;
            });
            result.SimulatedSeconds = solver.SimulatedTime;
            result.Final = FluidDiagnostics.Measure(last, settings, scene.Container);
            result.MeanDensityError = result.Final.MeanDensityError;

            foreach (var (T, Z) in Experiments.MartinMoyce.Where(p => p.T <= untilT))
            {
                double simulated = FrontCurve.At(result.Front, T);
                result.Compared.Add((T, Z, simulated));
            }
            var errors = result.Compared.Select(c => Math.Abs(c.simulated - c.measured) / c.measured).ToList();
            result.MeanError = errors.Average();
            result.MaxError = errors.Max();
            return result;
        }

        // ---------------------------------------------------------------- conservation

        /// <summary>A free blob with random velocities, no gravity, walls out of reach: |dP| / sum m|v| after 500 steps.</summary>
        public static (double drift, double scale, bool reachedWall) Momentum(IComputeDevice device, CaseSize size)
        {
            float half = size == CaseSize.Small ? 0.1f : 0.16f;
            var blob = new FluidScene { Settings = FluidSettings.Seed2003(), Container = new Box(new Vector3(-0.6f), new Vector3(0.6f)), Jitter = 0.1f };
            blob.Settings.Gravity = Vector3.Zero;
            blob.Blocks.Add(new FluidBlock(new Box(new Vector3(-half), new Vector3(half))));
            var random = new Random(2);
            var scene = new FluidScene { Container = blob.Container, Settings = blob.Settings };
            foreach (FluidParticle p in ParticleLattice.Fill(blob))
                scene.Particles.Add(new FluidParticle(p.Position,
                    new Vector3((float)random.NextDouble() - 0.5f, (float)random.NextDouble() - 0.5f, (float)random.NextDouble() - 0.5f)));

            using var solver = Runner.Open(device, scene);
            FluidDiagnostics before = FluidDiagnostics.Measure(solver.ReadState(), scene.Settings, scene.Container);
            solver.Step(500);
            ParticleState state = solver.ReadState();
            FluidDiagnostics after = FluidDiagnostics.Measure(state, scene.Settings, scene.Container);
            bool reached = state.Positions.Any(p => Math.Max(Math.Abs(p.X), Math.Max(Math.Abs(p.Y), Math.Abs(p.Z))) >= 0.6f);
            return ((after.Momentum - before.Momentum).Length, before.MomentumMagnitudeSum, reached);
        }

        public sealed class EnergyResult
        {
            public readonly List<(double t, double kinetic, double potential, double internalEnergy)> Series = new List<(double, double, double, double)>();
            public double RelativeDrift;
        }

        /// <summary>
        /// An inviscid block dropped in a closed box with walls that reflect without loss: kinetic plus
        /// potential plus, for Muller2003, the internal energy of the equation of state,
        /// e(rho) = k (ln(rho / rho0) + rho0 / rho - 1) per unit mass (from de = p / rho^2 drho); an
        /// incompressible method stores none. Reported, not judged: the clamp at the walls and the
        /// explicit step are not energy-conserving.
        /// </summary>
        public static EnergyResult Energy(IComputeDevice device, CaseSize size, PressureMethod method = PressureMethod.Muller2003)
        {
            float s = size == CaseSize.Small ? 0.02f : 0.01f;
            FluidSettings settings = method == PressureMethod.Muller2003 ? Water(s, 300f, 0f, (float)(2e-4 * s / 0.01)) : Water(method, s, 0f);
            settings.Restitution = 1f;
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.4f, 0.4f, 0.1f)), Settings = settings };
            scene.Blocks.Add(new FluidBlock(new Box(new Vector3(0, 0.1f, 0), new Vector3(0.16f, 0.3f, 0.1f))));

            var result = new EnergyResult();
            using var solver = Runner.Open(device, scene);
            double m = settings.ParticleMass, k = settings.Stiffness, rho0 = settings.RestDensity;
            Runner.Run(device, solver, 1.0, 0.02, (t, state) =>
            {
                double kinetic = 0, potential = 0, internalEnergy = 0;
                for (int i = 0; i < state.Count; i++)
                {
                    Vector4 v = state.Velocities[i];
                    kinetic += 0.5 * m * (v.X * v.X + v.Y * v.Y + v.Z * v.Z);
                    potential += m * G * state.Positions[i].Y;
                    double rho = t == 0 ? rho0 : state.Densities[i];
                    if (method == PressureMethod.Muller2003)
                        internalEnergy += m * k * (Math.Log(rho / rho0) + rho0 / rho - 1);
                }
                result.Series.Add((t, kinetic, potential, internalEnergy));
                return true;
            });
            double initial = result.Series[0].kinetic + result.Series[0].potential + result.Series[0].internalEnergy;
            var end = result.Series[result.Series.Count - 1];
            result.RelativeDrift = (end.kinetic + end.potential + end.internalEnergy - initial) / initial;
            return result;
        }
    }
}
