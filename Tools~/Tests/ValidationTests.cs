using System;
using System.Linq;
using NUnit.Framework;
using Rill.Sph.Core;
using Rill.Sph.Host.Validation;

namespace Rill.Sph.Tests.Host
{
    /// <summary>The small versions of `rill validate`'s cases, on both devices.</summary>
    [TestFixture(Devices.Vulkan), TestFixture(Devices.Cpu)]
    public class ValidationTests
    {
        readonly string deviceName;

        public ValidationTests(string deviceName) => this.deviceName = deviceName;

        IComputeDevice Device => Devices.Named(deviceName);

        /// <summary>
        /// Müller's averaged pressure force, -sum m (p_i + p_j) / (2 rho_j) grad W, for a linear pressure
        /// field on a cubic lattice: the share of the true gradient it produces. The p_i half cancels
        /// by symmetry, so this is half the lattice's gradient consistency.
        /// </summary>
        static double AveragedForceShareOfGradient(double ratio)
        {
            var kernels = new SmoothingKernels(ratio);
            double sum = 0;
            int reach = (int)Math.Ceiling(ratio);
            for (int x = -reach; x <= reach; x++)
            for (int y = -reach; y <= reach; y++)
            for (int z = -reach; z <= reach; z++)
            {
                var d = new Double3(-x, -y, -z);
                double r = d.Length;
                if (r == 0 || r >= ratio) continue;
                sum += 0.5 * y * kernels.SpikyGradient(d, r).Y;
            }
            return sum;
        }

        [Test]
        public void TheTankSettlesWithTheHydrostaticPressureTheSeedMethodPredicts()
        {
            Cases.TankResult tank = Cases.Tank(Device, CaseSize.Small, ValidateCommand.DefaultTankStiffness);
            double predicted = 1 / AveragedForceShareOfGradient(1.7);
            TestContext.Progress.WriteLine($"tank: slope {tank.PressureSlope:0.000} (seed predicts {predicted:0.000}), " +
                                           $"density error {tank.MeanDensityError:P3}, speed RMS {tank.RmsSpeed:0.0000} max {tank.ResidualSpeed:0.0000} m/s");
            Assert.That(tank.Final.NanCount + tank.Final.OutsideCount, Is.EqualTo(0));
            Assert.That(tank.MeanDensityError, Is.LessThanOrEqualTo(ValidateCommand.TankDensityLimit));
            Assert.That(tank.RmsSpeed, Is.LessThanOrEqualTo(ValidateCommand.TankRmsSpeedLimit));
            Assert.That(tank.ProfileError, Is.Not.EqualTo(double.PositiveInfinity), "the column settled into a profile");
            // Pressure grows with depth, but steeper than rho0 g: the averaged force carries only part of
            // the gradient, up to the lattice's prediction; how much depends on the packing it settles in.
            Assert.That(predicted, Is.GreaterThan(2.0));
            Assert.That(tank.PressureSlope, Is.GreaterThan(1.2).And.LessThan(1.1 * predicted));
            var deepest = tank.Profile.OrderBy(p => p.depth).Last();
            var shallowest = tank.Profile.OrderBy(p => p.depth).First();
            Assert.That(deepest.pressure, Is.GreaterThan(shallowest.pressure + 0.5 * (deepest.reference - shallowest.reference)));
        }

        [Test]
        public void TheDamBreakFrontAdvancesLikeTheExperimentWithinItsKnownLag()
        {
            Cases.DamBreakResult dam = Cases.DamBreak(Device, Cases.DamBreakScene(CaseSize.Small));
            TestContext.Progress.WriteLine($"dam break: {dam.Particles} particles, front error mean {dam.MeanError:P1} max {dam.MaxError:P1}");
            Assert.That(dam.Final.NanCount + dam.Final.OutsideCount, Is.EqualTo(0));
            Assert.That(dam.Front.First().Z, Is.EqualTo(1.0).Within(0.05), "the front starts at the column's edge");
            for (int i = 1; i < dam.Front.Count; i++)
                Assert.That(dam.Front[i].Z, Is.GreaterThanOrEqualTo(dam.Front[i - 1].Z - 0.05), $"the front retreats at T = {dam.Front[i].T:0.00}");
            // The viscous seed lags the experiment: about 17% at this size (Documentation~/accuracy.md).
            Assert.That(dam.MeanError, Is.LessThan(0.3));
            Assert.That(dam.Compared.Last().simulated, Is.GreaterThan(2.5));
        }

        [Test]
        public void TheDfsphDamBreakStaysIncompressibleAndTracksTheExperiment()
        {
            // 2,048 particles to T = 3. Measured on lavapipe: the front 9.3 % ahead of Martin & Moyce on average
            // (14.5 % at most), mean compression 0.07 %, 3.6 density and 1.4 divergence iterations per step.
            Cases.DamBreakResult dam = Cases.DamBreak(Device, Cases.DamBreakScene(CaseSize.Small, method: PressureMethod.Dfsph));
            TestContext.Progress.WriteLine($"Dfsph dam break: {dam.Particles} particles, front error mean {dam.MeanError:P1} max {dam.MaxError:P1}, " +
                                           $"compression {dam.Final.MeanCompression:P3}, penetrations {dam.Final.Penetrations}");
            Assert.That(dam.Final.NanCount + dam.Final.OutsideCount, Is.EqualTo(0));
            Assert.That(dam.Final.MeanCompression, Is.LessThanOrEqualTo(0.002), "the constant-density solve holds");
            for (int i = 1; i < dam.Front.Count; i++)
                Assert.That(dam.Front[i].Z, Is.GreaterThanOrEqualTo(dam.Front[i - 1].Z - 0.05), $"the front retreats at T = {dam.Front[i].T:0.00}");
            Assert.That(dam.MeanError, Is.LessThan(0.15));
            Assert.That(dam.MaxError, Is.LessThan(0.2));
        }

        [Test]
        public void EveryHardCaseFinishesCleanlyOrIsRefused()
        {
            foreach (var (name, scene, duration, speedScale) in HardCases.All())
            {
                HardCases.Outcome plain = HardCases.Run(Device, name, scene.Clone(), duration, speedScale, adaptive: false);
                HardCases.Outcome guarded = HardCases.Run(Device, name, scene.Clone(), duration, speedScale, adaptive: true);
                TestContext.Progress.WriteLine($"{name}: fixed {plain.Summary}; adaptive {guarded.Summary}");
                Assert.That(plain.Healthy, Is.True, name + " with a fixed step: " + plain.Summary);
                Assert.That(guarded.Finished && guarded.Healthy, Is.True, name + " with the adaptive step: " + guarded.Summary);
            }
        }

        [Test]
        public void TheCflGuardRescuesTheStepsTheFixedStepRefuses()
        {
            var cases = HardCases.All().ToDictionary(c => c.name);
            foreach (string name in new[] { "very high stiffness (k = 1e6)", "time step 1.5x the stability limit" })
            {
                var (_, scene, duration, speedScale) = cases[name];
                HardCases.Outcome plain = HardCases.Run(Device, name, scene.Clone(), duration, speedScale, adaptive: false);
                Assert.That(plain.Rejected, Does.Contain("TimeStep").And.Contain("stability limit"), name);
                HardCases.Outcome guarded = HardCases.Run(Device, name, scene.Clone(), duration, speedScale, adaptive: true);
                Assert.That(guarded.Finished && guarded.Healthy, Is.True, name + ": " + guarded.Summary);
            }
            var (_, atLimit, d, scale) = cases["time step at the stability limit"];
            HardCases.Outcome limit = HardCases.Run(Device, "at the limit", atLimit.Clone(), d, scale, adaptive: false);
            Assert.That(limit.Calm, Is.True, "a fixed step at the limit runs: " + limit.Summary);
        }

        [Test]
        public void TheAdaptiveClockAdvancesByTheStepsItChose()
        {
            var (_, scene, _, _) = HardCases.All().First(c => c.name == "jet at 20 m/s into a wall");
            scene = scene.Clone();
            scene.Settings.AdaptiveTimeStep = true;
            scene.Settings.TimeStep = 0.01f;
            using var solver = new FluidSolver(Device, scene);
            solver.Step();
            double h = scene.Settings.SmoothingRadius, c = scene.Settings.SoundSpeed;
            Assert.That(solver.SimulatedTime, Is.LessThanOrEqualTo(scene.Settings.CourantNumber * h / (c + 20) * 1.001), "the jet's speed shortens the first step");
            solver.Step(49);
            var (shortest, longest) = solver.AdaptiveStepRange;
            Assert.That(shortest, Is.GreaterThan(0));
            Assert.That(longest, Is.LessThanOrEqualTo(scene.Settings.TimeStep));
            Assert.That(solver.SimulatedTime, Is.InRange(50 * shortest * 0.999, 50 * longest * 1.001));
        }

        [Test]
        public void ALightBoxFloatsAndAHeavyOneSinks()
        {
            ColliderCases.Floating light = ColliderCases.Float(Device, 500, 0.3), heavy = ColliderCases.Float(Device, 2000, 0.3);
            foreach (ColliderCases.Floating f in new[] { light, heavy })
                TestContext.Progress.WriteLine($"box of {f.BodyDensity} kg/m^3: draught {1000 * f.Draught:F1} mm (Archimedes {1000 * f.ArchimedesDraught:F1}), " +
                    $"bottom {1000 * f.BottomAboveFloor:F1} mm above the floor, speed {f.FinalSpeed:F3} m/s; {f.Particles} p., {f.Steps} steps, {f.WallSeconds:F0} s");
            Assert.That(light.BottomAboveFloor, Is.GreaterThan(0.05), "the light box floats");
            Assert.That(Math.Abs(light.DraughtError), Is.LessThan(0.25), "near Archimedes' draught");
            Assert.That(heavy.BottomAboveFloor, Is.LessThan(light.BottomAboveFloor - 0.03), "the heavy box sinks below the light one");
        }

        [Test]
        public void NoColliderCaseLeaksAtSmallSize()
        {
            foreach (var (name, scene, duration) in ColliderCases.All(CaseSize.Small))
            {
                ColliderCases.Outcome o = ColliderCases.Run(Device, name, scene, duration);
                TestContext.Progress.WriteLine($"{name}: {o.Particles} p., {o.Steps} steps, {o.ColliderPenetrations} pen. in colliders, " +
                    $"{o.ColliderSprayContacts} spray, {o.WallPenetrations} at the walls, {o.MostInsideAtASample} inside at a sample, {o.WallSeconds:F1} s");
                Assert.That(o.Final.NanCount, Is.Zero, name);
                Assert.That(o.ColliderPenetrations, Is.Zero, name);
                Assert.That(o.MostInsideAtASample, Is.Zero, name);
            }
        }

        [Test]
        public void ParetoFrontKeepsOnlyUnbeatenPoints()
        {
            var front = Plots.Pareto(new[] { (1.0, 0.5, "a"), (2.0, 0.6, "b"), (3.0, 0.1, "c"), (0.5, 0.9, "d") });
            Assert.That(front.Select(p => p.label), Is.EqualTo(new[] { "d", "a", "c" }));
        }
    }
}
