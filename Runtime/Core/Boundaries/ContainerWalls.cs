using System;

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
        /// Gamma_b and G_b of a particle at x in the box with kernel support h, every wall moved out by offset
        /// (WallOffset), plus the contact layer of each face within contactReach of it (ContactVolume; none when 0). The walls'
        /// half-spaces overlap at edges and corners, so Gamma_b is their union, 1 - prod_f (1 - Gamma_f): exact for
        /// one wall, where two walls meet (1/4) and in a corner (1/8), and what a separable kernel gives everywhere.
        /// It stands for sum_b V_b W_ib; G_b, its gradient with respect to x, stands for sum_b V_b grad W_ib and
        /// points into the walls.
        /// </summary>
        public static (double VolumeFraction, Double3 Gradient) Sample(Double3 x, Box box, double h, double offset, double contactReach = 0)
        {
            var sum = new BoundarySum(h, offset, contactReach);
            sum.AddContainer(x, box);
            BoundarySample b = sum.Result;
            return (b.VolumeFraction, b.Gradient);
        }

        /// <summary>
        /// The contact layer's share at a face, 1/2 (CONTACT_VOLUME of ContainerWalls.hlsl): within contactReach of a
        /// face a particle's wall share grows by ContactVolume (1 - d / contactReach)^3. The integrals alone make the
        /// density of a particle by a wall independent of its distance (the wall's share rises as the fluid's falls),
        /// so nothing in the density constraint would hold the first layer off the face against the fluid's pressure;
        /// at a real wall the particle's own volume does. Part of Gamma_b, it enters density, factor, compression rate
        /// and push alike (Documentation~/methods.md, "Boundaries").
        /// </summary>
        public const double ContactVolume = 0.5;

        /// <summary>How far from a face the contact layer reaches: a quarter of the spacing, inside the half spacing at which a lattice's first layer sits, so rest density is unchanged.</summary>
        public static double ContactReach(double spacing) => 0.25 * spacing;

        /// <summary>
        /// How far each wall is moved out (m) so that a lattice at rest spacing filling the half-space, its
        /// first layer at spacing / 2 from the plane as ParticleLattice puts it, reads exactly rho0 there:
        /// the integrals are exact for a continuum, and the lattice samples the kernel coarsely (at h = 2 s its
        /// first layer would read 1.038 rho0, Documentation~/methods.md). Found by bisection; 0 if no offset in
        /// [0, h / 2] gets there.
        /// </summary>
        public static double WallOffset(double spacing, double h)
        {
            var kernel = new CubicSpline(h);
            double volume = spacing * spacing * spacing;
            int reach = (int)Math.Ceiling(h / spacing);
            double lattice = 0;
            for (int i = 0; i <= reach; i++)
            for (int j = -reach; j <= reach; j++)
            for (int k = -reach; k <= reach; k++)
                lattice += volume * kernel.W(spacing * Math.Sqrt(i * i + j * j + k * k));

            double missing = 1 - lattice;
            double lo = 0, hi = 0.5 * h;
            if (VolumeFraction((0.5 * spacing + lo) / h) <= missing) return 0;
            if (VolumeFraction((0.5 * spacing + hi) / h) > missing) return hi;
            for (int step = 0; step < 60; step++)
            {
                double mid = 0.5 * (lo + hi);
                if (VolumeFraction((0.5 * spacing + mid) / h) > missing) lo = mid;
                else hi = mid;
            }
            return 0.5 * (lo + hi);
        }

        static double Clamp01(double s) => s < 0 ? 0 : s > 1 ? 1 : s;
    }
}
