using System;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests
{
    public class CubicSplineTests
    {
        const double H = 0.04;
        static readonly CubicSpline Kernel = new CubicSpline(H);

        [Test]
        public void IntegratesToOneOverItsSupport()
        {
            // 4 pi int_0^h W(r) r^2 dr by Simpson's rule; the knot at h/2 falls on a node.
            const int n = 20000;
            double step = H / n, sum = 0;
            for (int i = 0; i <= n; i++)
            {
                double r = i * step;
                double weight = i == 0 || i == n ? 1 : i % 2 == 1 ? 4 : 2;
                sum += weight * Kernel.W(r) * r * r;
            }
            Assert.That(4 * Math.PI * sum * step / 3, Is.EqualTo(1.0).Within(1e-9));
        }

        [Test]
        public void PeaksAtEightOverPiHCubedAndIsContinuousAtTheKnot()
        {
            Assert.That(Kernel.W(0), Is.EqualTo(8 / (Math.PI * H * H * H)).Within(1e-9 * Kernel.K));
            double below = Kernel.W(0.5 * H * (1 - 1e-12)), above = Kernel.W(0.5 * H * (1 + 1e-12));
            Assert.That(above, Is.EqualTo(below).Within(1e-9 * Kernel.K));
            Assert.That(below, Is.EqualTo(Kernel.K / 4).Within(1e-9 * Kernel.K));
        }

        [TestCase(0.03, 0.0, 0.0)]
        [TestCase(0.1, 0.2, -0.15)]
        [TestCase(0.3, -0.2, 0.1)]
        [TestCase(0.45, 0.1, 0.1)]
        [TestCase(0.52, 0.05, -0.1)]
        [TestCase(0.4, 0.4, 0.4)]
        [TestCase(-0.6, 0.3, 0.2)]
        [TestCase(0.9, 0.1, 0.0)]
        public void GradientMatchesFiniteDifferences(double qx, double qy, double qz)
        {
            var x = new Double3(qx * H, qy * H, qz * H);
            Double3 gradient = Kernel.Gradient(x, x.Length);
            double delta = 1e-7 * H;
            for (int axis = 0; axis < 3; axis++)
            {
                var e = new Double3(axis == 0 ? delta : 0, axis == 1 ? delta : 0, axis == 2 ? delta : 0);
                double difference = (Kernel.W((x + e).Length) - Kernel.W((x - e).Length)) / (2 * delta);
                Assert.That(gradient[axis], Is.EqualTo(difference).Within(1e-6 * Kernel.L / H), $"axis {axis}");
            }
        }

        [Test]
        public void GradientIsZeroAtTheCentreAndPointsInwards()
        {
            Assert.That(Kernel.Gradient(Double3.Zero, 0).Length, Is.EqualTo(0.0));
            for (double q = 0.05; q < 1; q += 0.05)
            {
                var x = new Double3(q * H, 0, 0);
                Assert.That(Kernel.Gradient(x, x.Length).X, Is.LessThan(0), $"q = {q}");
            }
        }

        [TestCase(1.0)]
        [TestCase(1.0001)]
        [TestCase(1.5)]
        [TestCase(10.0)]
        public void VanishesAtAndBeyondTheSupport(double rOverH)
        {
            double r = rOverH * H;
            Assert.That(Kernel.W(r), Is.EqualTo(0.0));
            Assert.That(Kernel.Gradient(new Double3(0, r, 0), r).Length, Is.EqualTo(0.0));
        }
    }
}
