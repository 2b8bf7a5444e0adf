using System.Linq;
using NUnit.Framework;
using Rill.Sph.Core;
using UnityEngine;
using Vector3 = System.Numerics.Vector3;

namespace Rill.Sph.Tests
{
    /// <summary>Scenes and comparisons shared by the backend tests: the host's GpuVsReferenceTests, in Unity.</summary>
    static class TestScenes
    {
        /// <summary>A block of a few hundred particles settling in a small box, with the seed's method (Seed2003).</summary>
        public static FluidScene SettlingBlock()
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.24f, 0.3f, 0.24f)), Jitter = 0.1f, Seed = 11, Settings = FluidSettings.Seed2003() };
            scene.Blocks.Add(new FluidBlock(new Box(new Vector3(0.02f, 0, 0.02f), new Vector3(0.18f, 0.16f, 0.18f))));
            return scene;
        }

        /// <summary>Samples~/DamBreak's box and block, filled at the spacing that gives about `particles` particles, with the seed's method.</summary>
        public static FluidScene DamBreak(int particles)
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(1.6f, 1.0f, 0.4f)), Settings = FluidSettings.Seed2003() };
            var block = new Box(Vector3.Zero, new Vector3(0.4f, 0.8f, 0.4f));
            float spacing = (float)System.Math.Cbrt(0.4 * 0.8 * 0.4 / particles);
            scene.Settings.ParticleSpacing = spacing;
            scene.Settings.SmoothingRadius = 1.7f * spacing;
            scene.Settings.TimeStep = (float)System.Math.Min(scene.Settings.TimeStep, 0.9 * scene.Settings.StableTimeStep);
            scene.Blocks.Add(new FluidBlock(block));
            return scene;
        }

        public static void AssertOneStepMatches(ParticleState state, ReferenceSolver reference)
        {
            double maxForce = reference.Forces.Max(f => f.Length);
            Assert.That(maxForce, Is.GreaterThan(0));
            for (int i = 0; i < reference.Count; i++)
            {
                Assert.That(state.Densities[i], Is.EqualTo(reference.Densities[i]).Within(1e-5 * reference.Densities[i]), $"density of particle {i}");
                Double3 error = new Double3(state.Forces[i]) - reference.Forces[i];
                Assert.That(error.Length, Is.LessThanOrEqualTo(1e-4 * maxForce), $"force of particle {i}");
            }
        }

        /// <summary>
        /// The cubic-spline methods against their double references: density, velocity and pressure each within
        /// the given share (per particle, of the largest speed, of the largest pressure); prints the worst of each.
        /// </summary>
        public static void AssertMatchesTheReference(ParticleState state, ReferenceParticles reference, string label,
            double densityTolerance = 1e-5, double velocityTolerance = 1e-5, double pressureTolerance = 1e-4)
        {
            double maxSpeed = reference.Velocities.Max(v => v.Length), maxPressure = reference.Pressures.Max();
            double worstDensity = 0, worstVelocity = 0, worstPressure = 0;
            for (int i = 0; i < reference.Count; i++)
            {
                worstDensity = System.Math.Max(worstDensity, System.Math.Abs(state.Densities[i] - reference.Densities[i]) / reference.Densities[i]);
                worstVelocity = System.Math.Max(worstVelocity, (new Double3(state.Velocities[i]) - reference.Velocities[i]).Length / maxSpeed);
                worstPressure = System.Math.Max(worstPressure, System.Math.Abs(state.Pressures[i] - reference.Pressures[i]) / maxPressure);
            }
            TestContext.Progress.WriteLine($"{label}: density {worstDensity:E2}, velocity {worstVelocity:E2}, pressure {worstPressure:E2} (relative)");
            Assert.That(maxPressure, Is.GreaterThan(0), "the block is under pressure");
            Assert.That(worstDensity, Is.LessThanOrEqualTo(densityTolerance));
            Assert.That(worstVelocity, Is.LessThanOrEqualTo(velocityTolerance));
            Assert.That(worstPressure, Is.LessThanOrEqualTo(pressureTolerance));
        }

        public static void AssertPositionsMatch(ParticleState state, ReferenceSolver reference, double tolerance)
        {
            for (int i = 0; i < reference.Count; i++)
            {
                double gap = (new Double3(state.Positions[i]) - reference.Positions[i]).Length;
                Assert.That(gap, Is.LessThanOrEqualTo(tolerance), $"position of particle {i}");
            }
        }

        /// <summary>The package's .compute assets, from the resource players load too (Unity only; the host runs the Burst tests).</summary>
        public static ComputeShader[] PackageShaders()
        {
#if UNITY_EDITOR
            ComputeShader[] shaders = FluidShaders.Find(out string missing);
            if (shaders == null) Assert.Fail(missing);
            return shaders;
#else
            Assert.Ignore("The compute shaders come from the package's resource, which needs Unity.");
            return null;
#endif
        }
    }
}
