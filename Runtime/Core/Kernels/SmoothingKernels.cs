using System;

namespace Rill.Sph.Core
{
    /// <summary>
    /// The smoothing kernels of Müller, Charypar &amp; Gross 2003 in double precision; the twin of
    /// Shaders/SmoothingKernels.hlsl, which reads the scales from FluidConstants.
    /// </summary>
    public readonly struct SmoothingKernels
    {
        public readonly double H, H2;
        public readonly double Poly6Scale, SpikyScale, SpikyGradientScale, ViscosityScale, ViscosityLaplacianScale;

        /// <summary>Below this distance a pair has no defined direction.</summary>
        public readonly double MinDistance;

        public SmoothingKernels(double h)
        {
            H = h;
            H2 = h * h;
            double h3 = h * h * h, h6 = h3 * h3, h9 = h6 * h3;
            Poly6Scale = 315.0 / (64.0 * Math.PI * h9);
            SpikyScale = 15.0 / (Math.PI * h6);
            SpikyGradientScale = -45.0 / (Math.PI * h6);
            ViscosityScale = 15.0 / (2.0 * Math.PI * h3);
            ViscosityLaplacianScale = 45.0 / (Math.PI * h6);
            MinDistance = 1e-6 * h;
        }

        /// <summary>Eq. 20, taking r^2.</summary>
        public double Poly6(double r2)
        {
            double q = Math.Max(H2 - r2, 0.0);
            return Poly6Scale * q * q * q;
        }

        /// <summary>Eq. 21.</summary>
        public double Spiky(double r)
        {
            double q = Math.Max(H - r, 0.0);
            return SpikyScale * q * q * q;
        }

        /// <summary>Gradient of eq. 21 at d = x_i - x_j, |d| = r.</summary>
        public Double3 SpikyGradient(Double3 d, double r)
        {
            double q = Math.Max(H - r, 0.0);
            return SpikyGradientScale * q * q / Math.Max(r, MinDistance) * d;
        }

        /// <summary>Eq. 22, for 0 &lt; r.</summary>
        public double ViscosityKernel(double r)
        {
            if (r >= H) return 0.0;
            double q = r / H;
            return ViscosityScale * (-0.5 * q * q * q + q * q + 0.5 / q - 1.0);
        }

        /// <summary>Laplacian of eq. 22.</summary>
        public double ViscosityLaplacian(double r) => ViscosityLaplacianScale * Math.Max(H - r, 0.0);
    }
}
