using System.Collections.Generic;
using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph
{
    public enum FluidPreset
    {
        /// <summary>The defaults: Dfsph, incompressible, at 0.01 Pa s, ten times water's viscosity, which 2 cm particles need (FluidSettings.Water).</summary>
        Water,
        /// <summary>Dfsph at 10 Pa s: the slow, thick look of Rill 0.1 (FluidSettings.Honey).</summary>
        Honey,
        /// <summary>The seed's Müller et al. 2003 method and parameters, to reproduce its results (FluidSettings.Seed2003).</summary>
        Seed2003,
    }

    /// <summary>
    /// The core's FluidSettings as an asset, so that scenes can share one and the inspector edits it while the
    /// simulation runs. One serialized field per row of FluidSettings.Table, named by its key, and the method blocks as
    /// the core's own classes; the tooltips, sliders and which block shows come from the table (FluidSettingsAssetEditor),
    /// and FluidSettingsAssetTests checks these fields, ToSettings, ApplyPreset and Matches against the table.
    /// Validate() is the rule.
    /// </summary>
    [CreateAssetMenu(fileName = "Fluid Settings", menuName = "Rill/Fluid Settings", order = 400)]
    public sealed class FluidSettingsAsset : ScriptableObject
    {
        static readonly FluidSettings Defaults = new FluidSettings();

        public PressureMethod method = Defaults.Method;
        public float particleSpacing = Defaults.ParticleSpacing;
        public float smoothingRadius = Defaults.SmoothingRadius;
        public float restDensity = Defaults.RestDensity;
        public float stiffness = Defaults.Stiffness;
        public float viscosity = Defaults.Viscosity;
        public float timeStep = Defaults.TimeStep;
        public bool adaptiveTimeStep = Defaults.AdaptiveTimeStep;
        public float courantNumber = Defaults.CourantNumber;
        public float restitution = Defaults.Restitution;
        public Vector3 gravity = new Vector3(Defaults.Gravity.X, Defaults.Gravity.Y, Defaults.Gravity.Z);
        public NeighbourSort sort = Defaults.Sort;
        public DfsphSettings dfsph = new DfsphSettings();
        public WcsphSettings wcsph = new WcsphSettings();

        /// <summary>The core settings, gravity still in world space.</summary>
        public FluidSettings ToSettings() => new FluidSettings
        {
            Method = method,
            Dfsph = (dfsph ?? new DfsphSettings()).Clone(),
            Wcsph = (wcsph ?? new WcsphSettings()).Clone(),
            ParticleSpacing = particleSpacing,
            SmoothingRadius = smoothingRadius,
            RestDensity = restDensity,
            Stiffness = stiffness,
            Viscosity = viscosity,
            TimeStep = timeStep,
            AdaptiveTimeStep = adaptiveTimeStep,
            CourantNumber = courantNumber,
            Restitution = restitution,
            Gravity = new System.Numerics.Vector3(gravity.x, gravity.y, gravity.z),
            Sort = sort,
        };

        public IReadOnlyList<SettingsProblem> Validate() => ToSettings().Validate();

        public void ApplyPreset(FluidPreset preset)
        {
            FluidSettings p = preset switch
            {
                FluidPreset.Honey => FluidSettings.Honey(),
                FluidPreset.Seed2003 => FluidSettings.Seed2003(),
                _ => FluidSettings.Water(),
            };
            method = p.Method;
            dfsph = p.Dfsph.Clone();
            wcsph = p.Wcsph.Clone();
            particleSpacing = p.ParticleSpacing;
            smoothingRadius = p.SmoothingRadius;
            restDensity = p.RestDensity;
            stiffness = p.Stiffness;
            viscosity = p.Viscosity;
            timeStep = p.TimeStep;
            adaptiveTimeStep = p.AdaptiveTimeStep;
            courantNumber = p.CourantNumber;
            restitution = p.Restitution;
            gravity = new Vector3(p.Gravity.X, p.Gravity.Y, p.Gravity.Z);
            sort = p.Sort;
        }

        /// <summary>Whether these are the values s was made from: running simulators compare each frame, so edits from the inspector and from scripts both take effect.</summary>
        public bool Matches(FluidSettings s) =>
            s.Method == method && s.Dfsph.SameAs(dfsph ?? new DfsphSettings()) && s.Wcsph.SameAs(wcsph ?? new WcsphSettings()) &&
            s.ParticleSpacing == particleSpacing && s.SmoothingRadius == smoothingRadius && s.RestDensity == restDensity &&
            s.Stiffness == stiffness && s.Viscosity == viscosity && s.TimeStep == timeStep &&
            s.AdaptiveTimeStep == adaptiveTimeStep && s.CourantNumber == courantNumber && s.Restitution == restitution &&
            s.Gravity.X == gravity.x && s.Gravity.Y == gravity.y && s.Gravity.Z == gravity.z && s.Sort == sort;

    }
}
