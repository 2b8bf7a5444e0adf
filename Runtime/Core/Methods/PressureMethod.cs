namespace Rill.Sph.Core
{
    /// <summary>How pressure keeps the fluid from compressing (Documentation~/methods.md).</summary>
    public enum PressureMethod
    {
        /// <summary>Divergence-free SPH (Bender &amp; Koschier 2015, 2017): iterates to a set density error; large steps.</summary>
        Dfsph,
        /// <summary>Weakly compressible SPH (Becker &amp; Teschner 2007): Tait equation, explicit, small steps.</summary>
        Wcsph,
        /// <summary>The seed's method (Müller, Charypar &amp; Gross 2003), kept to reproduce its results.</summary>
        Muller2003,
    }
}
