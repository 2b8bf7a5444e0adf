namespace Rill.Sph.Core
{
    /// <summary>
    /// The six faces of the container as half-spaces filled with fluid at rest, in double precision:
    /// the cubic spline (CubicSpline) integrated exactly over a half-space and over a plane, as in
    /// Documentation~/methods.md ("Boundaries"). The twin of the walls in Shaders/Boundaries.
    /// </summary>
    public static class ContainerWalls
    {
        /// <summary>
        /// Gamma(s), the kernel's integral over the half-space beyond a plane at distance d = s h: the share
        /// of the particle's support inside the wall. s is clamped to [0, 1]: a particle past the plane
        /// counts as on it (Gamma = 1/2), one farther than h feels nothing (Gamma = 0).
        /// </summary>
        public static double VolumeFraction(double s)
        {
            s = Clamp01(s);
            if (s <= 0.5)
            {
                double s2 = s * s, s3 = s2 * s;
                return 0.5 - 7.0 * s / 5.0 + 8.0 * s3 / 3.0 - 24.0 * s3 * s2 / 5.0 + 16.0 * s3 * s3 / 5.0;
            }
            double u = 1.0 - s, u2 = u * u;
            return 8.0 / 15.0 * u2 * u2 * u * (1.0 + 2.0 * s);
        }

        /// <summary>
        /// A(s) = h times the kernel's integral over the plane at distance d = s h, so that
        /// dGamma/dd = -A(s) / h; s is clamped to [0, 1] as in VolumeFraction.
        /// </summary>
        public static double PlaneIntegral(double s)
        {
            s = Clamp01(s);
            if (s <= 0.5)
            {
                double s2 = s * s, s4 = s2 * s2;
                return 7.0 / 5.0 - 8.0 * s2 + 24.0 * s4 - 96.0 * s4 * s / 5.0;
            }
            double u = 1.0 - s, u2 = u * u;
            return 8.0 / 5.0 * u2 * u2 * (1.0 + 4.0 * s);
        }

        /// <summary>
        /// Gamma_b and G_b of a particle at x in the box with kernel support h: Gamma_b = sum_f Gamma(d_f / h)
        /// stands for sum_b V_b W_ib, and G_b = sum_f -(A(d_f / h) / h) n_f, the gradient of Gamma_b with
        /// respect to x, for sum_b V_b grad W_ib; it points into the walls. Only faces nearer than h count.
        /// Edges and corners count the overlap of two half-spaces twice, as methods.md accepts.
        /// </summary>
        public static (double VolumeFraction, Double3 Gradient) Sum(Double3 x, Box box, double h)
        {
            double gamma = 0;
            double gx = 0, gy = 0, gz = 0;
            AddAxis(x.X, box.Min.X, box.Max.X, h, ref gamma, ref gx);
            AddAxis(x.Y, box.Min.Y, box.Max.Y, h, ref gamma, ref gy);
            AddAxis(x.Z, box.Min.Z, box.Max.Z, h, ref gamma, ref gz);
            return (gamma, new Double3(gx, gy, gz));
        }

        // The lower face has inward normal +e, the upper one -e; d is measured along that normal.
        static void AddAxis(double x, double lo, double hi, double h, ref double gamma, ref double gradient)
        {
            double below = x - lo, above = hi - x;
            if (below < h)
            {
                gamma += VolumeFraction(below / h);
                gradient -= PlaneIntegral(below / h) / h;
            }
            if (above < h)
            {
                gamma += VolumeFraction(above / h);
                gradient += PlaneIntegral(above / h) / h;
            }
        }

        static double Clamp01(double s) => s < 0 ? 0 : s > 1 ? 1 : s;
    }
}
