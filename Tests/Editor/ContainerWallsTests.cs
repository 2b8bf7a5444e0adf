using System;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests
{
    public class ContainerWallsTests
    {
        const double H = 0.04;
        static readonly CubicSpline Kernel = new CubicSpline(H);

        // Simpson's rule of f over [a, b] with n (even) intervals.
        static double Simpson(Func<double, double> f, double a, double b, int n)
        {
            double step = (b - a) / n, sum = 0;
            for (int i = 0; i <= n; i++)
                sum += (i == 0 || i == n ? 1 : i % 2 == 1 ? 4 : 2) * f(a + i * step);
            return sum * step / 3;
        }

        // The kernel over the plane at distance d from the particle, in polar coordinates on the plane.
        static double KernelOverPlane(double d)
            => Simpson(rho => Kernel.W(Math.Sqrt(rho * rho + d * d)) * 2 * Math.PI * rho, 0, Math.Sqrt(Math.Max(H * H - d * d, 0)), 2000);

        // The kernel over the half-space beyond the plane at distance d: the plane integrals stacked up.
        static double KernelOverHalfSpace(double d) => Simpson(KernelOverPlane, d, H, 400);

        [TestCase(0.0)]
        [TestCase(0.1)]
        [TestCase(0.25)]
        [TestCase(0.4)]
        [TestCase(0.5)]
        [TestCase(0.6)]
        [TestCase(0.8)]
        [TestCase(0.95)]
        public void MatchTheKernelIntegratedOverAHalfSpaceAndAPlane(double s)
        {
            Assert.That(ContainerWalls.VolumeFraction(s), Is.EqualTo(KernelOverHalfSpace(s * H)).Within(1e-6));
            Assert.That(ContainerWalls.PlaneIntegral(s) / H, Is.EqualTo(KernelOverPlane(s * H)).Within(1e-6 / H));
        }

        [Test]
        public void HaveTheirLimitsAndAreContinuousAtOneHalf()
        {
            Assert.That(ContainerWalls.VolumeFraction(0), Is.EqualTo(0.5).Within(1e-15));
            Assert.That(ContainerWalls.VolumeFraction(1), Is.EqualTo(0.0).Within(1e-15));
            Assert.That(ContainerWalls.PlaneIntegral(1), Is.EqualTo(0.0).Within(1e-15));
            // Past the plane a particle counts as on it; beyond the support it feels nothing.
            Assert.That(ContainerWalls.VolumeFraction(-0.3), Is.EqualTo(0.5).Within(1e-15));
            Assert.That(ContainerWalls.PlaneIntegral(-0.3), Is.EqualTo(1.4).Within(1e-15));
            Assert.That(ContainerWalls.VolumeFraction(1.7), Is.EqualTo(0.0));
            Assert.That(ContainerWalls.PlaneIntegral(1.7), Is.EqualTo(0.0));

            const double epsilon = 1e-12;
            Assert.That(ContainerWalls.VolumeFraction(0.5 + epsilon), Is.EqualTo(ContainerWalls.VolumeFraction(0.5 - epsilon)).Within(1e-10));
            Assert.That(ContainerWalls.PlaneIntegral(0.5 + epsilon), Is.EqualTo(ContainerWalls.PlaneIntegral(0.5 - epsilon)).Within(1e-10));
            Assert.That(ContainerWalls.VolumeFraction(0.5), Is.EqualTo(1.0 / 30).Within(1e-15));
            Assert.That(ContainerWalls.PlaneIntegral(0.5), Is.EqualTo(0.3).Within(1e-15));
        }

        [TestCase(0.05)]
        [TestCase(0.3)]
        [TestCase(0.5)]
        [TestCase(0.7)]
        [TestCase(0.9)]
        public void TheVolumeFractionFallsWithDistanceAtTheRateOfThePlaneIntegral(double s)
        {
            double d = s * H, delta = 1e-6 * H;
            double slope = (ContainerWalls.VolumeFraction((d + delta) / H) - ContainerWalls.VolumeFraction((d - delta) / H)) / (2 * delta);
            Assert.That(slope, Is.EqualTo(-ContainerWalls.PlaneIntegral(s) / H).Within(1e-6 / H));
        }

        static readonly Box Unit = new Box(Vector3.Zero, Vector3.One);

        [Test]
        public void FarFromEveryFaceTheWallsAddNothing()
        {
            var (gamma, gradient) = ContainerWalls.Sample(new Double3(0.5, 0.5, 0.5), Unit, H, 0);
            Assert.That(gamma, Is.EqualTo(0.0));
            Assert.That(gradient.Length, Is.EqualTo(0.0));
        }

        [TestCase(0.3)]
        [TestCase(0.7)]
        public void TheGradientPointsIntoTheNearestFace(double s)
        {
            var (gamma, gradient) = ContainerWalls.Sample(new Double3(0.5, 1 - s * H, 0.5), Unit, H, 0);
            Assert.That(gamma, Is.EqualTo(ContainerWalls.VolumeFraction(s)).Within(1e-12));
            Assert.That(gradient.Y, Is.EqualTo(ContainerWalls.PlaneIntegral(s) / H).Within(1e-9 / H));
            Assert.That(gradient.Y, Is.GreaterThan(0));
            Assert.That(gradient.X, Is.EqualTo(0.0));
            Assert.That(gradient.Z, Is.EqualTo(0.0));
        }

        [TestCase(0.01, 0.02, 0.03)]
        [TestCase(0.99, 0.015, 0.5)]
        [TestCase(0.5, 0.97, 0.985)]
        [TestCase(0.035, 0.5, 0.99)]
        public void TheGradientIsTheSlopeOfTheVolumeFractionAtEdgesAndCorners(double x, double y, double z)
        {
            var p = new Double3(x, y, z);
            Double3 gradient = ContainerWalls.Sample(p, Unit, H, 0.1 * H).Gradient;
            double delta = 1e-6 * H;
            for (int axis = 0; axis < 3; axis++)
            {
                var e = new Double3(axis == 0 ? delta : 0, axis == 1 ? delta : 0, axis == 2 ? delta : 0);
                double slope = (ContainerWalls.Sample(p + e, Unit, H, 0.1 * H).VolumeFraction - ContainerWalls.Sample(p - e, Unit, H, 0.1 * H).VolumeFraction) / (2 * delta);
                Assert.That(gradient[axis], Is.EqualTo(slope).Within(1e-6 / H), $"axis {axis}");
            }
        }

        [TestCase(0, 2.0)]
        [TestCase(1, 2.0)]
        [TestCase(2, 2.0)]
        [TestCase(0, 1.7)]
        public void ALatticeBesideAWallHasRestDensityWithTheWallOffset(int layer, double ratio)
        {
            // A cubic lattice at spacing s filling y > 0, its first layer s/2 from the wall (as ParticleLattice
            // fills a block against a wall). Without the offset the first layer reads 3.8 % too dense at h = 2 s:
            // the lattice layer that would continue into the wall weighs 0.150, the half-space beyond s/2 holds
            // Gamma(1/4) = 0.188 (methods.md, "Boundaries"). WallOffset moves the plane out until it reads 1.
            double s = H / ratio;
            double offset = ContainerWalls.WallOffset(s, H);
            var box = new Box(new Vector3(-1, 0, -1), new Vector3(1, 1, 1));
            var x = new Double3(0.5 * s, (layer + 0.5) * s, 0.5 * s);
            double walls = ContainerWalls.Sample(x, box, H, offset).VolumeFraction;
            double fluid = 0;
            for (int i = -5; i <= 5; i++)
            for (int j = 0; j <= layer + 5; j++)
            for (int k = -5; k <= 5; k++)
            {
                var xj = new Double3((i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s);
                fluid += s * s * s * Kernel.W((x - xj).Length);
            }
            Assert.That(offset, Is.GreaterThan(0).And.LessThan(0.5 * H));
            Assert.That(fluid + walls, Is.EqualTo(1.0).Within(layer == 0 ? 1e-6 : 0.01), $"layer {layer}, offset {offset / s:0.###} s");
            if (layer == 0)
                Assert.That(fluid + ContainerWalls.Sample(x, box, H, 0).VolumeFraction, Is.GreaterThan(1.01), "without the offset the first layer is compressed");
        }

        [TestCase(2, 0.997)]
        [TestCase(3, 0.992)]
        public void ALatticeInAnEdgeOrCornerIsNearRestDensityWithTheOffset(int walls, double expected)
        {
            // The first-layer particle where two (or three) walls meet, h = 2 s: the union of the offset
            // half-spaces leaves it within 1 % of rho0, where a sum of the walls would read 1.095 (1.170).
            const double s = H / 2;
            double offset = ContainerWalls.WallOffset(s, H);
            var box = new Box(new Vector3(0, 0, walls == 3 ? 0 : -1), new Vector3(1, 1, 1));
            var x = new Double3(0.5 * s, 0.5 * s, walls == 3 ? 0.5 * s : 0.5);
            double fluid = 0;
            for (int i = 0; i <= 6; i++)
            for (int j = 0; j <= 6; j++)
            for (int k = -30; k <= 30; k++)
            {
                var xj = new Double3((i + 0.5) * s, (j + 0.5) * s, walls == 3 ? (k + 0.5) * s : 0.5 + k * s);
                if (walls == 3 && k < 0) continue;
                fluid += s * s * s * Kernel.W((x - xj).Length);
            }
            double total = fluid + ContainerWalls.Sample(x, box, H, offset).VolumeFraction;
            Assert.That(total, Is.EqualTo(expected).Within(0.002));
        }

        [Test]
        public void WhereTwoWallsMeetTheirVolumesAreTheUnionNotTheSum()
        {
            // On the line where two perpendicular walls meet, a quarter of the support is fluid side for any
            // radial kernel; so 3/4 is inside the walls, where a sum would give 1/2 + 1/2.
            var (gamma, _) = ContainerWalls.Sample(new Double3(0.5, 0, 0), new Box(new Vector3(-1, 0, 0), new Vector3(1, 1, 1)), H, 0);
            Assert.That(gamma, Is.EqualTo(0.75).Within(1e-12));
            var (corner, _) = ContainerWalls.Sample(Double3.Zero, new Box(Vector3.Zero, Vector3.One), H, 0);
            Assert.That(corner, Is.EqualTo(1 - 0.125).Within(1e-12));
        }
    }
}
