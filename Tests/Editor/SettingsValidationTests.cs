using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests
{
    public class SettingsValidationTests
    {
        static FluidScene ValidScene()
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(1, 1, 1)) };
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.2f, 0.2f, 0.2f))));
            return scene;
        }

        [Test]
        public void DefaultsAreValid()
        {
            Assert.That(new FluidSettings().Validate(), Is.Empty);
            Assert.That(ValidScene().Validate(), Is.Empty);
        }

        static readonly float[] NotPositive = { 0f, -1f, float.NaN, float.PositiveInfinity, float.NegativeInfinity };

        [Test]
        public void EveryPositiveParameterRejectsZeroNegativeNaNAndInfinity(
            [Values("ParticleSpacing", "SmoothingRadius", "RestDensity", "Stiffness", "TimeStep")] string parameter,
            [ValueSource(nameof(NotPositive))] float value)
        {
            var settings = new FluidSettings();
            typeof(FluidSettings).GetField(parameter).SetValue(settings, value);
            var problems = settings.Validate();
            Assert.That(problems.Select(p => p.Parameter), Has.Member(parameter));
            var problem = problems.First(p => p.Parameter == parameter);
            Assert.That(problem.ToString(), Does.StartWith(parameter + " = "));
            Assert.That(problem.Allowed, Is.Not.Empty);
        }

        [TestCase("Viscosity", -0.5f)]
        [TestCase("Viscosity", float.NaN)]
        [TestCase("Viscosity", float.PositiveInfinity)]
        [TestCase("Restitution", -0.1f)]
        [TestCase("Restitution", 1.5f)]
        [TestCase("Restitution", float.NaN)]
        [TestCase("TimeStep", 1f)]
        public void RangesAreEnforced(string parameter, float value)
        {
            var settings = new FluidSettings();
            typeof(FluidSettings).GetField(parameter).SetValue(settings, value);
            Assert.That(settings.Validate().Select(p => p.Parameter), Is.EqualTo(new[] { parameter }));
        }

        [Test]
        public void ZeroViscosityAndRestitutionAreAllowed()
        {
            var settings = new FluidSettings { Viscosity = 0, Restitution = 0 };
            Assert.That(settings.Validate(), Is.Empty);
        }

        [Test]
        public void NonFiniteGravityIsNamedByAxis()
        {
            var settings = new FluidSettings { Gravity = new Vector3(0, float.NaN, float.NegativeInfinity) };
            Assert.That(settings.Validate().Select(p => p.Parameter), Is.EquivalentTo(new[] { "Gravity.y", "Gravity.z" }));
        }

        [Test]
        public void SmoothingRadiusMustStayWithinItsRatioToTheSpacing()
        {
            var tooSmall = new FluidSettings { ParticleSpacing = 0.02f, SmoothingRadius = 0.01f };
            var tooLarge = new FluidSettings { ParticleSpacing = 0.02f, SmoothingRadius = 0.2f };
            Assert.That(tooSmall.Validate().Single().Parameter, Is.EqualTo("SmoothingRadius"));
            Assert.That(tooLarge.Validate().Single().Allowed, Does.Contain("times ParticleSpacing"));
        }

        [Test]
        public void EveryProblemIsReportedAtOnce()
        {
            var settings = new FluidSettings { RestDensity = -1, Stiffness = float.NaN, TimeStep = 0, Restitution = 2 };
            Assert.That(settings.Validate().Select(p => p.Parameter),
                Is.EquivalentTo(new[] { "RestDensity", "Stiffness", "TimeStep", "Restitution" }));
            var error = new FluidSettingsException(settings.Validate());
            Assert.That(error.Message, Does.Contain("RestDensity = -1").And.Contain("Restitution = 2"));
        }

        [Test]
        public void InvertedContainerIsRejected()
        {
            FluidScene scene = ValidScene();
            scene.Container = new Box(new Vector3(1, 0, 0), new Vector3(0, 1, 1));
            Assert.That(scene.Validate().Single().Parameter, Is.EqualTo("Container"));
            Assert.That(scene.Validate().Single().Allowed, Does.Contain("Min < Max"));
        }

        [Test]
        public void NonFiniteContainerIsRejected()
        {
            FluidScene scene = ValidScene();
            scene.Container = new Box(Vector3.Zero, new Vector3(1, float.PositiveInfinity, 1));
            Assert.That(scene.Validate().Select(p => p.Parameter), Has.Member("Container"));
        }

        [Test]
        public void FluidOutsideTheContainerIsRejected()
        {
            FluidScene scene = ValidScene();
            scene.Blocks.Add(new FluidBlock(new Box(new Vector3(0.9f, 0, 0), new Vector3(1.2f, 0.2f, 0.2f))));
            scene.Particles.Add(new FluidParticle(new Vector3(0.5f, -0.1f, 0.5f)));
            var names = scene.Validate().Select(p => p.Parameter).ToList();
            Assert.That(names, Is.EquivalentTo(new[] { "Blocks[1]", "Particles[0]" }));
        }

        [Test]
        public void ZeroParticlesIsRejected()
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, Vector3.One) };
            Assert.That(scene.Validate().Single().Parameter, Is.EqualTo("particle count"));

            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.5f, 0.5f, 0.001f))));
            Assert.That(scene.Validate().Single().Allowed, Does.Contain("at least 1"));
        }

        [Test]
        public void TooManyGridCellsIsRejected()
        {
            FluidScene scene = ValidScene();
            scene.Container = new Box(Vector3.Zero, new Vector3(100, 100, 100));
            Assert.That(scene.Validate().Single().Parameter, Is.EqualTo("grid cells"));
        }

        [TestCase(-0.1f)]
        [TestCase(0.5f)]
        [TestCase(float.NaN)]
        public void JitterIsBounded(float jitter)
        {
            FluidScene scene = ValidScene();
            scene.Jitter = jitter;
            Assert.That(scene.Validate().Single().Parameter, Is.EqualTo("Jitter"));
        }

        [Test]
        public void ParticleMassFollowsRestDensityAndSpacing()
        {
            var settings = new FluidSettings { ParticleSpacing = 0.02f, RestDensity = 1000 };
            Assert.That(settings.ParticleMass, Is.EqualTo(0.008f).Within(1e-7f));
        }

        [Test]
        public void AFixedTimeStepBeyondTheStabilityLimitIsRejected()
        {
            var settings = new FluidSettings { Method = PressureMethod.Muller2003, AdaptiveTimeStep = false, Stiffness = 1e6f, Viscosity = 0 };
            double limit = 0.5 * settings.SmoothingRadius / Math.Sqrt(1e6);
            Assert.That(settings.StableTimeStep, Is.EqualTo(limit).Within(1e-9));
            SettingsProblem problem = settings.Validate().Single();
            Assert.That(problem.Parameter, Is.EqualTo("TimeStep"));
            Assert.That(problem.Allowed, Does.Contain("stability limit").And.Contain("AdaptiveTimeStep"));

            settings.TimeStep = (float)limit * 0.999f;
            Assert.That(settings.Validate(), Is.Empty, "a step at the limit is allowed");
        }

        [Test]
        public void WcsphRefusesAFixedStepBeyondItsSoundSpeedLimit()
        {
            var settings = new FluidSettings { Method = PressureMethod.Wcsph, AdaptiveTimeStep = false, Viscosity = 0, TimeStep = 1e-3f };
            settings.Wcsph.SoundSpeed = 40;
            Assert.That(settings.StableTimeStep, Is.EqualTo(0.5 * settings.SmoothingRadius / 40).Within(1e-9));
            Assert.That(settings.Validate().Single().Parameter, Is.EqualTo("TimeStep"));
            settings.Method = PressureMethod.Dfsph;
            Assert.That(settings.Validate(), Is.Empty, "Dfsph has no sound speed to limit its step");
        }

        [TestCase("MaxDensityError", 0f)]
        [TestCase("MaxDensityError", float.NaN)]
        [TestCase("MaxDivergenceError", -1f)]
        [TestCase("WarmStart", 1.5f)]
        public void EveryDfsphParameterOutsideItsRangeIsNamed(string parameter, float value)
        {
            FluidSettings settings = FluidSettings.Water();
            typeof(DfsphSettings).GetField(parameter).SetValue(settings.Dfsph, value);
            SettingsProblem problem = settings.Validate().Single();
            Assert.That(problem.Parameter, Is.EqualTo("Dfsph." + parameter));
            Assert.That(problem.Allowed, Does.Contain("["));
            settings.Method = PressureMethod.Muller2003;
            settings.AdaptiveTimeStep = true;
            Assert.That(settings.Validate(), Is.Empty, "another method ignores the Dfsph block");
        }

        [Test]
        public void IterationCountsMustBeOrdered()
        {
            FluidSettings settings = FluidSettings.Water();
            settings.Dfsph.MaxIterations = 3;
            settings.Dfsph.MinDensityIterations = 5;
            Assert.That(settings.Validate().Single().Parameter, Is.EqualTo("Dfsph.MinDensityIterations"));
            settings.Dfsph.MaxIterations = 0;
            Assert.That(settings.Validate().Select(p => p.Parameter), Has.Member("Dfsph.MaxIterations"));
        }

        [Test]
        public void CloneSharesNoMethodBlock()
        {
            var settings = new FluidSettings();
            FluidSettings copy = settings.Clone();
            copy.Dfsph.MaxIterations = 7;
            copy.Wcsph.SoundSpeed = 5;
            Assert.That(settings.Dfsph.MaxIterations, Is.Not.EqualTo(7));
            Assert.That(settings.Wcsph.SoundSpeed, Is.Not.EqualTo(5));
        }

        [Test]
        public void TheAdaptiveTimeStepAcceptsAnyMaximumStep()
        {
            var settings = new FluidSettings { Stiffness = 1e6f, TimeStep = 0.01f, AdaptiveTimeStep = true };
            Assert.That(settings.Validate(), Is.Empty);
            settings.CourantNumber = 0;
            Assert.That(settings.Validate().Single().Parameter, Is.EqualTo("CourantNumber"));
        }

        [Test]
        public void TheViscousLimitFollowsMorrisFoxAndZhu()
        {
            var settings = new FluidSettings { Viscosity = 1000f, Stiffness = 1f };
            double nu = 1000.0 / settings.RestDensity;
            Assert.That(settings.ViscousTimeLimit, Is.EqualTo(0.125 * settings.SmoothingRadius * settings.SmoothingRadius / nu).Within(1e-9));
            Assert.That(settings.StableTimeStep, Is.EqualTo(settings.ViscousTimeLimit).Within(1e-12));
            Assert.That(new FluidSettings { Viscosity = 0 }.ViscousTimeLimit, Is.EqualTo(double.PositiveInfinity));
        }
    }
}
