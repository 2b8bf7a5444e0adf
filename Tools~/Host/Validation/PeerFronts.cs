namespace Rill.Sph.Host.Validation
{
    /// <summary>
    /// The idealised dam break (WallCases.DamBreak's: a column a = 0.1 m wide and 2a high let go at once in a tank 5a long,
    /// slip walls) as SPlisHSPlasH DFSPH runs it, fronts (T, Z) as WallCases counts them: the furthest particle whose own
    /// fluid density (cubic spline, support 2 s, the peer's particle mass, walls left out) is above rho0 / 2, interpolated to
    /// T = 0, 0.1, ... 3 between the peer's exports.
    ///
    /// Run on this machine on 2026-12-21, built outside the repository (Documentation~/accuracy.md, "SPlisHSPlasH at the same
    /// resolution", gives the commands): SPlisHSPlasH commit c5a063ddd33d0172ce951f412fec769929ff57ee (2025-11-28, version
    /// 2.16.0), CompactNSearch d29db414 (its pinned commit is not public). Its 2-D mode ("sim2D"), DFSPH
    /// (simulationMethod 4), cubic spline kernel and gradient, particleRadius s/2, volume-map walls (boundaryHandlingMethod 2)
    /// with no boundary viscosity (slip), Standard viscosity 1e-5 m^2/s (Rill's 0.01 Pa s), its defaults otherwise: cflMethod 1,
    /// cflFactor 0.5, steps up to 5 ms, density tolerance 0.01 %, divergence 0.1 %, 2 to 100 iterations. The column starts on
    /// Rill's lattice, (i + 1/2) s; the peer's particle mass 0.8 (2r)^2 rho0 starts it at 0.8 rho0, as its own dam-break scenes.
    /// These are the peer's figures, not Rill's.
    /// </summary>
    public static class PeerFronts
    {
        /// <summary>a/32 (2,048 particles), 460 steps, 26.5 density + 1.6 divergence iterations a step.</summary>
        public static readonly (double T, double Z)[] SplishSplashA32 =
        {
            (0.0, 0.984), (0.1, 0.993), (0.2, 1.006), (0.3, 1.031), (0.4, 1.064), (0.5, 1.072), (0.6, 1.115), (0.7, 1.170),
            (0.8, 1.233), (0.9, 1.302), (1.0, 1.390), (1.1, 1.461), (1.2, 1.546), (1.3, 1.634), (1.4, 1.693), (1.5, 1.787),
            (1.6, 1.884), (1.7, 1.984), (1.8, 2.092), (1.9, 2.205), (2.0, 2.277), (2.1, 2.390), (2.2, 2.511), (2.3, 2.661),
            (2.4, 2.784), (2.5, 2.913), (2.6, 3.048), (2.7, 3.209), (2.8, 3.348), (2.9, 3.491), (3.0, 3.639),
        };

        /// <summary>a/64 (8,192 particles), 915 steps, 34.3 density + 1.2 divergence iterations a step.</summary>
        public static readonly (double T, double Z)[] SplishSplashA64 =
        {
            (0.0, 0.992), (0.1, 0.999), (0.2, 1.013), (0.3, 1.039), (0.4, 1.056), (0.5, 1.093), (0.6, 1.136), (0.7, 1.192),
            (0.8, 1.228), (0.9, 1.279), (1.0, 1.348), (1.1, 1.411), (1.2, 1.483), (1.3, 1.563), (1.4, 1.651), (1.5, 1.738),
            (1.6, 1.836), (1.7, 1.942), (1.8, 2.067), (1.9, 2.170), (2.0, 2.289), (2.1, 2.411), (2.2, 2.538), (2.3, 2.668),
            (2.4, 2.801), (2.5, 2.937), (2.6, 3.077), (2.7, 3.220), (2.8, 3.366), (2.9, 3.515), (3.0, 3.666),
        };
    }
}
