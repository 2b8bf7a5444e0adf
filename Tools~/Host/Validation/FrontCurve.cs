using System;
using System.Collections.Generic;
using System.Linq;

namespace Rill.Sph.Host.Validation
{
    /// <summary>A surge front as (T, Z) points in time order (Experiments): read between its points, and against Martin &amp; Moyce.</summary>
    public static class FrontCurve
    {
        /// <summary>Z at T, straight between the points either side; the last Z past the end.</summary>
        public static double At(IReadOnlyList<(double T, double Z)> curve, double T)
        {
            for (int i = 1; i < curve.Count; i++)
                if (curve[i].T >= T)
                {
                    var (t0, z0) = curve[i - 1];
                    var (t1, z1) = curve[i];
                    return z0 + (z1 - z0) * (T - t0) / Math.Max(t1 - t0, 1e-12);
                }
            return curve[curve.Count - 1].Z;
        }

        /// <summary>(Z - Martin &amp; Moyce) / Martin &amp; Moyce at their points up to T = 3: most ahead, most behind.</summary>
        public static (double ahead, double behind) AgainstMartinMoyce(IReadOnlyList<(double T, double Z)> curve)
        {
            var errors = Experiments.MartinMoyce.Where(p => p.T <= 3).Select(p => (At(curve, p.T) - p.Z) / p.Z).ToList();
            return (errors.Max(), -errors.Min());
        }
    }
}
