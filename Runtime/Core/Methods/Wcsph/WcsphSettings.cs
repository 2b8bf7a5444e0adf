using System;
using System.Collections.Generic;

namespace Rill.Sph.Core
{
    /// <summary>The parameters of the Wcsph method only (Documentation~/methods.md, "Wcsph").</summary>
    [Serializable]
    public sealed class WcsphSettings
    {
        /// <summary>
        /// Speed of sound c (m/s) of the Tait equation, B = rho0 c^2 / 7. Becker &amp; Teschner 2007 keep the
        /// density error near 1 % with c about ten times the largest flow speed; the step shrinks as 1 / c.
        /// </summary>
        public float SoundSpeed = 30f;

        /// <summary>The Tait exponent gamma of Becker &amp; Teschner 2007.</summary>
        public const float Exponent = 7f;

        public WcsphSettings Clone() => (WcsphSettings)MemberwiseClone();

        /// <summary>B of the Tait equation p = B ((rho / rho0)^7 - 1).</summary>
        public float TaitStiffness(float restDensity) => restDensity * SoundSpeed * SoundSpeed / Exponent;

        internal void Validate(List<SettingsProblem> problems)
            => FluidSettings.InRange(problems, "Wcsph." + nameof(SoundSpeed), SoundSpeed, 0.01f, 1e4f, "a number in [0.01, 10000] m/s");
    }
}
