using System;
using System.Linq;
using NUnit.Framework;
using Rill.Sph.Host.Validation;

namespace Rill.Sph.Tests.Host
{
    /// <summary>The dam-break front against Martin &amp; Moyce alone and against the band of both experiments (WallCases.FrontResult).</summary>
    public class FrontComparisonTests
    {
        static double Upper(double T)
        {
            var ko = Experiments.KoshizukaOka;
            int i = Array.FindIndex(ko, p => p.T >= T);
            double z = i <= 0 ? ko[Math.Max(i, 0)].Z : ko[i - 1].Z + (ko[i].Z - ko[i - 1].Z) * (T - ko[i - 1].T) / (ko[i].T - ko[i - 1].T);
            return Math.Max(z, Experiments.MartinMoyce.First(p => p.T == T).Z);
        }

        static WallCases.FrontResult Front(Func<double, double, double> z)
        {
            var f = new WallCases.FrontResult();
            f.Front.Add((0, 1));
            foreach (var (T, Z) in Experiments.MartinMoyce.Where(p => p.T <= 3))
                f.Front.Add((T, z(T, Z)));
            return f;
        }

        [Test]
        public void AFrontAFifthAheadOfTheBandsUpperEdgeIsAFifthAheadOfIt()
        {
            WallCases.FrontResult f = Front((T, Z) => 1.2 * Upper(T));
            Assert.That(f.AheadOfTheExperiments(), Is.EqualTo(0.2).Within(1e-9));
            Assert.That(f.AgainstMartinMoyce().ahead, Is.GreaterThan(0.2), "Koshizuka & Oka run ahead of Martin & Moyce somewhere");
        }

        [Test]
        public void TheGapToAPeersFrontIsItsLargestRelativeDifferenceFromHalfToThree()
        {
            var peer = PeerFronts.SplishSplashA32;
            var ahead = peer.Select(p => (p.T, Z: p.T >= 0.5 && p.T <= 3 ? p.Z * (p.T == 2.0 ? 1.08 : 1.02) : p.Z * 2)).ToArray();
            Assert.That(WallCases.FrontGap(peer, peer), Is.EqualTo(0).Within(1e-12));
            Assert.That(WallCases.FrontGap(ahead, peer), Is.EqualTo(0.08).Within(1e-9), "T outside [0.5, 3] does not count; the worst point does");
        }

        [Test]
        public void AFrontOnMartinAndMoyceIsWithinTheBand()
        {
            WallCases.FrontResult f = Front((T, Z) => Z);
            Assert.That(f.AgainstMartinMoyce().ahead, Is.EqualTo(0).Within(1e-12));
            Assert.That(f.AheadOfTheExperiments(), Is.LessThanOrEqualTo(0));
        }
    }
}
