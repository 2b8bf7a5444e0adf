using System;

namespace Rill.Sph.Core
{
    /// <summary>
    /// The cubic spline kernel of Monaghan 1992 with support h (not 2h), normalised in 3D, in double
    /// precision: the twin of Shaders/Common/CubicSpline.hlsl, as written in Documentation~/methods.md
    /// ("Kernels"). Wcsph and Dfsph use it for densities and gradients.
    /// </summary>
    public readonly struct CubicSpline
    {
        public readonly double H;

        /// <summary>k = 8 / (pi h^3) scales W; l = 48 / (pi h^3) = 6 k scales dW/dq.</summary>
        public readonly double K, L;

        public CubicSpline(double h)
        {
            H = h;
            K = 8.0 / (Math.PI * h * h * h);
            L = 48.0 / (Math.PI * h * h * h);
        }

        /// <summary>W at distance r.</summary>
        public double W(double r)
        {
            double q = r / H;
            if (q <= 0.5) return K * (6.0 * q * q * (q - 1.0) + 1.0);
            if (q <= 1.0)
            {
                double u = 1.0 - q;
                return 2.0 * K * u * u * u;
            }
            return 0.0;
        }

        /// <summary>
        /// grad_i W at x_ij = x_i - x_j with r = |x_ij|. On the inner piece dW/dr / r = l (3q - 2) / h^2 is
        /// finite, so coincident particles need no guard against r = 0.
        /// </summary>
        public Double3 Gradient(Double3 xij, double r)
        {
            double q = r / H;
            if (q <= 0.5) return L * (3.0 * q - 2.0) / (H * H) * xij;
            if (q <= 1.0)
            {
                double u = 1.0 - q;
                return -L * u * u / (H * r) * xij;
            }
            return Double3.Zero;
        }
    }
}
