using System;
using System.Collections.Generic;
using System.Numerics;

namespace Rill.Sph.Core
{
    /// <summary>
    /// The physical and numerical parameters of a run, in SI units. The defaults are Water(): Dfsph at
    /// 2 cm spacing; Seed2003() keeps the defaults of Rill 0.1. Plain fields so that Unity can serialize
    /// them. Each method reads only its own block (Dfsph, Wcsph; Stiffness is Muller2003's) besides the
    /// shared fields. Each field is a row of Table, which holds its doc, range and key; its initialiser is its default.
    /// </summary>
    [Serializable]
    public sealed class FluidSettings
    {
        public PressureMethod Method = PressureMethod.Dfsph;
        public float ParticleSpacing = 0.02f;
        public float SmoothingRadius = 0.04f;
        public float RestDensity = 1000f;
        public float Stiffness = 300f;
        public float Viscosity = 0.01f;
        public float TimeStep = 4e-3f;
        public bool AdaptiveTimeStep = true;
        public float CourantNumber = 0.25f;
        public float Restitution = 0.3f;
        public Vector3 Gravity = new Vector3(0f, -9.81f, 0f);
        public NeighbourSort Sort = NeighbourSort.Counting;
        public DfsphSettings Dfsph = new DfsphSettings();
        public WcsphSettings Wcsph = new WcsphSettings();

        public static readonly SettingsTable Table = new SettingsTable(() => new FluidSettings())
        {
            Setting.Choice<FluidSettings, PressureMethod>(nameof(Method), s => (int)s.Method, (s, v) => s.Method = (PressureMethod)v,
                "How pressure keeps the fluid incompressible (methods.md): dfsph (Bender & Koschier 2017, the default) keeps the density at " +
                "rest with large steps; muller2003 is the seed's method (Müller, Charypar & Gross 2003); wcsph (Becker & Teschner 2007) is " +
                "experimental. Dfsph and Wcsph use the cubic spline: set the radius to twice the spacing."),
            Setting.Number(nameof(ParticleSpacing), (FluidSettings s) => ref s.ParticleSpacing, Interval.Above(0f),
                "Distance s between neighbouring particles at rest (m); each particle carries restDensity · s³ of mass.", unit: "m"),
            Setting.Number(nameof(SmoothingRadius), (FluidSettings s) => ref s.SmoothingRadius, Interval.Above(0f),
                "Kernel support radius h (m), also the cell size of the neighbour grid: twice the spacing for Dfsph's and Wcsph's cubic " +
                "spline, 1.7 times for Muller2003.", unit: "m", rule: $"{MinSmoothingRatio} to {MaxSmoothingRatio} times particleSpacing"),
            Setting.Number(nameof(RestDensity), (FluidSettings s) => ref s.RestDensity, Interval.Above(0f),
                "Rest density ρ0 (kg/m³); 1000 for water.", unit: "kg/m³"),
            Setting.Number(nameof(Stiffness), (FluidSettings s) => ref s.Stiffness, Interval.Above(0f),
                "k in the equation of state p = k (ρ − ρ0) (m²/s²); √k is the speed of sound. Stiffer compresses less but needs shorter steps.",
                unit: "m²/s²").Of(PressureMethod.Muller2003),
            Setting.Number(nameof(Viscosity), (FluidSettings s) => ref s.Viscosity, Interval.AtLeast(0f),
                "Dynamic viscosity μ (Pa·s); 0 skips the viscosity pass. Water is 0.001; the default, 0.01, damps what 2 cm particles cannot resolve.",
                unit: "Pa·s"),
            Setting.Number(nameof(TimeStep), (FluidSettings s) => ref s.TimeStep, Interval.OpenClosed(0f, MaxTimeStep),
                "Length of one substep (s); with adaptiveTimeStep, the longest a substep may be.", unit: "s",
                rule: "without adaptiveTimeStep at most the stability limit min(0.5 h / c, 0.125 h² ρ0 / μ)"),
            Setting.Flag(nameof(AdaptiveTimeStep), (FluidSettings s) => ref s.AdaptiveTimeStep,
                "Choose each substep on the GPU: min(timeStep, λ h / (c + v_max), λ √(h / 2 a_max), 0.125 h² ρ0 / μ) (Morris, Fox & Zhu 1997, " +
                "sec. 2.4), c the method's speed of sound (√k, wcsph.soundSpeed; none for Dfsph, whose limit is the CFL condition on velocity), " +
                "a_max over the non-pressure accelerations and Dfsph's last pressure solve."),
            Setting.Number(nameof(CourantNumber), (FluidSettings s) => ref s.CourantNumber, Interval.OpenClosed(0f, MaxCourantNumber),
                "λ in the adaptive step's limits; Morris et al. use 0.25."),
            Setting.Number(nameof(Restitution), (FluidSettings s) => ref s.Restitution, Interval.Closed(0f, 1f),
                "Share of its normal speed a particle keeps when it bounces off a wall."),
            Setting.Vector(nameof(Gravity), (FluidSettings s) => ref s.Gravity,
                "Acceleration of gravity (m/s²); the Unity asset gives it in world space."),
            Setting.Choice<FluidSettings, NeighbourSort>(nameof(Sort), s => (int)s.Sort, (s, v) => s.Sort = (NeighbourSort)v,
                "How particles are put into cell order each substep: counting (stable: ties kept in particle order) or bitonic (the same " +
                "order, slower); both give the same neighbour sets and repeat bit for bit."),
            Setting.Block<FluidSettings, DfsphSettings>(nameof(Dfsph), s => s.Dfsph, (s, v) => s.Dfsph = v, DfsphSettings.Table,
                "Dfsph's error bounds, iteration limits and warm starts.").Of(PressureMethod.Dfsph),
            Setting.Block<FluidSettings, WcsphSettings>(nameof(Wcsph), s => s.Wcsph, (s, v) => s.Wcsph = v, WcsphSettings.Table,
                "Wcsph's speed of sound.").Of(PressureMethod.Wcsph),
        };

        public const float MinSmoothingRatio = 1f;
        public const float MaxSmoothingRatio = 4f;
        public const float MaxTimeStep = 0.1f;
        public const float MaxCourantNumber = 1f;

        /// <summary>
        /// The speed of sound of the method's equation of state: sqrt(k) for Muller2003 (p = k (rho - rho0)),
        /// Wcsph.SoundSpeed, and none for the incompressible Dfsph.
        /// </summary>
        public float SoundSpeed => Method switch
        {
            PressureMethod.Muller2003 => MathF.Sqrt(Stiffness),
            PressureMethod.Wcsph => Wcsph.SoundSpeed,
            _ => 0f,
        };

        /// <summary>Explicit viscous diffusion is stable below 0.125 h^2 / nu (Morris et al. 1997); infinite without viscosity.</summary>
        public double ViscousTimeLimit => Viscosity > 0 ? 0.125 * SmoothingRadius * SmoothingRadius * RestDensity / Viscosity : double.PositiveInfinity;

        /// <summary>
        /// The longest fixed substep accepted: min(0.5 h / c, 0.125 h^2 rho0 / mu) for the explicit methods. In the
        /// 2,000-particle dam break Muller2003 blows up between 0.6 and 0.7 h / sqrt(k) (Documentation~/accuracy.md);
        /// fast particles lower the limit further, which the adaptive time step takes care of. Dfsph has no sound
        /// speed, so only the viscous limit and MaxTimeStep bound its fixed step.
        /// </summary>
        public double StableTimeStep => Method == PressureMethod.Dfsph
            ? ViscousTimeLimit
            : Math.Min(StableCourantNumber * SmoothingRadius / SoundSpeed, ViscousTimeLimit);

        public const double StableCourantNumber = 0.5;

        public float ParticleMass => RestDensity * ParticleSpacing * ParticleSpacing * ParticleSpacing;

        /// <summary>
        /// The length in the adaptive step's limits: h for the explicit methods (Morris et al. 1997), and two spacings for
        /// Dfsph, so that its step, and with it the distance a particle moves in one, does not change with h: at h = 2 s
        /// the two agree; at h = 3 s a step of lambda h would carry a particle 0.75 s towards a wall.
        /// </summary>
        public float CourantLength => Method == PressureMethod.Dfsph ? 2 * ParticleSpacing : SmoothingRadius;

        /// <summary>The defaults at this spacing: Dfsph, h = 2 spacing for the cubic spline, 0.01 Pa s, the clock on with steps up to 4 ms.</summary>
        public static FluidSettings Water(float spacing = 0.02f) => new FluidSettings
        {
            ParticleSpacing = spacing,
            SmoothingRadius = 2 * spacing,
        };

        /// <summary>Dfsph with 10 Pa s, ten thousand times water's viscosity: the slow, thick look of Rill 0.1.</summary>
        public static FluidSettings Honey()
        {
            FluidSettings honey = Water();
            honey.Viscosity = 10f;
            return honey;
        }

        /// <summary>
        /// The defaults of Rill 0.1 and the seed dissertation: Müller et al. 2003 with k = 300, mu = 10 Pa s and a
        /// fixed 0.4 ms step at h = 1.7 spacing, to reproduce the seed's results.
        /// </summary>
        public static FluidSettings Seed2003() => new FluidSettings
        {
            Method = PressureMethod.Muller2003,
            SmoothingRadius = 0.034f,
            Viscosity = 10f,
            TimeStep = 4e-4f,
            AdaptiveTimeStep = false,
        };

        /// <summary>A copy that shares no method block.</summary>
        public FluidSettings Clone()
        {
            var copy = new FluidSettings();
            Table.Copy(this, copy);
            return copy;
        }

        /// <summary>Every row of Table equal, the method blocks' too; allocates nothing.</summary>
        public bool SameAs(FluidSettings o) => Table.Same(this, o);

        /// <summary>Every problem at once, each naming the parameter, its value and what is allowed: Table's rows, then the rules between them.</summary>
        public IReadOnlyList<SettingsProblem> Validate()
        {
            var problems = new List<SettingsProblem>();
            Table.Validate(this, "", Method, problems);
            if (IsFinite(ParticleSpacing) && ParticleSpacing > 0 && IsFinite(SmoothingRadius) && SmoothingRadius > 0)
            {
                float ratio = SmoothingRadius / ParticleSpacing;
                if (ratio < MinSmoothingRatio || ratio > MaxSmoothingRatio)
                    problems.Add(new SettingsProblem(nameof(SmoothingRadius), SmoothingRadius,
                        $"between {MinSmoothingRatio} and {MaxSmoothingRatio} times ParticleSpacing ({ParticleSpacing}), i.e. " +
                        $"[{MinSmoothingRatio * ParticleSpacing}, {MaxSmoothingRatio * ParticleSpacing}]; it is {ratio:0.###} times"));
            }
            if (problems.Count == 0 && !AdaptiveTimeStep && TimeStep > StableTimeStep)
                problems.Add(new SettingsProblem(nameof(TimeStep), TimeStep,
                    $"at most {StableTimeStep:G3} s, the stability limit min(0.5 h / c, 0.125 h^2 rho0 / mu) of these settings; " +
                    "shorten it, or turn on AdaptiveTimeStep"));
            return problems;
        }

        internal static bool IsFinite(float x) => !float.IsNaN(x) && !float.IsInfinity(x);
    }
}
