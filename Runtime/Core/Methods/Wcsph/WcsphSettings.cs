using System;
using Constant = Rill.Sph.Core.KernelConstants<Rill.Sph.Core.FluidSettings>.Field;

namespace Rill.Sph.Core
{
    /// <summary>
    /// The parameters of the Wcsph method only (Documentation~/methods.md, "Wcsph"). Each field is a row of Table, which
    /// holds its doc, range and key; its initialiser is its default.
    /// </summary>
    [Serializable]
    public sealed class WcsphSettings
    {
        public float SoundSpeed = 30f;

        public static readonly SettingsTable Table = new SettingsTable(() => new WcsphSettings())
        {
            Setting.Number(nameof(SoundSpeed), (WcsphSettings s) => ref s.SoundSpeed, Interval.Closed(0.01f, 1e4f),
                "Speed of sound c of the Tait equation, B = ρ0 c² / 7. Becker & Teschner 2007 keep the density error near 1 % with c " +
                "about ten times the largest flow speed; the step shrinks as 1 / c.", unit: "m/s"),
        };

        /// <summary>The cbuffer WcsphConstants of Wcsph.compute (WcsphConstants.g.cs and WcsphConstants.cs.hlsl are generated from it).</summary>
        public static readonly KernelConstants<FluidSettings> Constants = new KernelConstants<FluidSettings>("WcsphConstants",
            Constant.Float("TaitStiffness", s => s.Wcsph.TaitStiffness(s.RestDensity), "B = rho0 c^2 / 7"));

        /// <summary>The Tait exponent gamma of Becker &amp; Teschner 2007.</summary>
        public const float Exponent = 7f;

        public WcsphSettings Clone() => (WcsphSettings)MemberwiseClone();

        /// <summary>Every row of Table equal.</summary>
        public bool SameAs(WcsphSettings o) => Table.Same(this, o);

        /// <summary>B of the Tait equation p = B ((rho / rho0)^7 - 1).</summary>
        public float TaitStiffness(float restDensity) => restDensity * SoundSpeed * SoundSpeed / Exponent;
    }
}
