using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Text.Json.Serialization;
using Rill.Sph.Core;
using Rill.Sph.Host.Vulkan;

namespace Rill.Sph.Host.Cli
{
    /// <summary>report.json of a run (fields documented in Documentation~/scene-format.md).</summary>
    public static class Report
    {
        public static Dictionary<string, object> Build(Simulation run, IComputeDevice device, FluidScene scene)
        {
            FluidSettings s = scene.Settings;
            return new Dictionary<string, object>
            {
                ["scene"] = run.SceneName,
                ["device"] = device.Name,
                ["deviceType"] = Commands.DeviceType(device),
                ["particles"] = run.Particles,
                ["particleFlow"] = scene.Emitters.Count + scene.Drains.Count > 0
                    ? new Dictionary<string, long>
                    {
                        ["capacity"] = run.Capacity,
                        ["finalParticles"] = run.FinalParticles,
                        ["emitted"] = run.Emitted,
                        ["drained"] = run.Drained,
                        ["emissionsSkipped"] = run.EmissionsSkipped,
                    }
                    : null,
                ["bodies"] = run.FinalBodies.Count > 0
                    ? run.FinalBodies.Select(b => new Dictionary<string, object>
                    {
                        ["center"] = new[] { b.Center.X, b.Center.Y, b.Center.Z },
                        ["velocity"] = new[] { b.Velocity.X, b.Velocity.Y, b.Velocity.Z },
                        ["angularVelocity"] = new[] { b.AngularVelocity.X, b.AngularVelocity.Y, b.AngularVelocity.Z },
                    }).ToList()
                    : null,
                ["steps"] = run.Steps,
                ["simulatedSeconds"] = run.SimulatedSeconds,
                ["adaptiveStepSeconds"] = run.AdaptiveStepRange.longest > 0
                    ? new Dictionary<string, double> { ["shortest"] = run.AdaptiveStepRange.shortest, ["longest"] = run.AdaptiveStepRange.longest }
                    : null,
                ["wallSeconds"] = run.WallSeconds,
                ["cpuSeconds"] = run.CpuSeconds,
                ["iterations"] = s.Method == PressureMethod.Dfsph
                    ? new Dictionary<string, double> { ["densityPerStep"] = run.Iterations.density, ["divergencePerStep"] = run.Iterations.divergence, ["solvesAtMaxIterations"] = run.Iterations.atLimit }
                    : null,
                ["maxNeighbourListOverflowShare"] = run.MaxListOverflowShare,
                ["msPerStep"] = new Dictionary<string, double>
                {
                    ["median"] = Simulation.Percentile(run.StepMilliseconds, 0.5),
                    ["p10"] = Simulation.Percentile(run.StepMilliseconds, 0.1),
                    ["p90"] = Simulation.Percentile(run.StepMilliseconds, 0.9),
                },
                ["frames"] = run.Frames > 0
                    ? new Dictionary<string, object>
                    {
                        ["count"] = run.Frames,
                        ["secondsPerFrame"] = Simulation.FrameSeconds,
                        ["msPerFrame"] = new Dictionary<string, double>
                        {
                            ["median"] = Simulation.Percentile(run.FrameMilliseconds, 0.5),
                            ["p10"] = Simulation.Percentile(run.FrameMilliseconds, 0.1),
                            ["p90"] = Simulation.Percentile(run.FrameMilliseconds, 0.9),
                        },
                        ["substepsPerFrame"] = run.SubstepsPerFrame,
                        ["submissionsPerFrame"] = run.SubmissionsPerFrame,
                        ["dispatchesPerFrame"] = run.DispatchesPerFrame,
                        ["waitsInsideFrames"] = run.WaitsInFrames,
                        ["throttleWaitsPerFrame"] = run.ThrottleWaitsPerFrame,
                        ["idleRoundsPerSubstep"] = run.IdleRoundsPerSubstep,
                        ["solvesOutOfRounds"] = run.SolvesOutOfRounds,
                        ["givenUpSeconds"] = run.GivenUpSeconds,
                    }
                    : null,
                ["kernelMsPerStep"] = run.KernelMillisecondsPerStep.OrderBy(k => k.Key).ToDictionary(k => k.Key, k => k.Value),
                ["kernelTimingProblem"] = run.TimingProblem,
                ["diagnostics"] = Diagnostics(run.Final),
                ["failure"] = run.Failure,
                ["settings"] = Settings(s),
                ["history"] = run.History.Select(h => new Dictionary<string, object>
                {
                    ["step"] = h.Step,
                    ["time"] = h.Time,
                    ["diagnostics"] = Diagnostics(h.Diagnostics),
                }).ToList(),
            };
        }

        /// <summary>The settings used, in the scene format's keys (FluidSettings.Table), with the derived particleMass; a method block its method does not run is null.</summary>
        public static Dictionary<string, object> Settings(FluidSettings s)
        {
            Dictionary<string, object> echo = FluidSettings.Table.Echo(s, s.Method);
            echo["particleMass"] = s.ParticleMass;
            return echo;
        }

        public static Dictionary<string, object> Diagnostics(FluidDiagnostics d) => new Dictionary<string, object>
        {
            ["meanDensityError"] = d.MeanDensityError,
            ["maxDensityError"] = d.MaxDensityError,
            ["meanCompression"] = d.MeanCompression,
            ["maxCompression"] = d.MaxCompression,
            ["penetrations"] = d.Penetrations,
            ["sprayContacts"] = d.SprayContacts,
            ["colliderPenetrations"] = d.ColliderPenetrations,
            ["colliderSprayContacts"] = d.ColliderSprayContacts,
            ["maxSpeed"] = d.MaxSpeed,
            ["kineticEnergy"] = d.KineticEnergy,
            ["momentum"] = new[] { d.Momentum.X, d.Momentum.Y, d.Momentum.Z },
            ["momentumMagnitudeSum"] = d.MomentumMagnitudeSum,
            ["centerOfMass"] = new[] { d.CenterOfMass.X, d.CenterOfMass.Y, d.CenterOfMass.Z },
            ["nanCount"] = d.NanCount,
            ["outsideCount"] = d.OutsideCount,
        };

        /// <summary>Writes report as JSON; a number that is not finite (a run that blew up) is written as null, so the file stays JSON.</summary>
        public static void Write(string path, object report)
        {
            var options = new JsonSerializerOptions { WriteIndented = true, IncludeFields = true };
            options.Converters.Add(new FiniteOrNull<double>(x => double.IsFinite(x), (w, x) => w.WriteNumberValue(x)));
            options.Converters.Add(new FiniteOrNull<float>(x => float.IsFinite(x), (w, x) => w.WriteNumberValue(x)));
            File.WriteAllText(path, JsonSerializer.Serialize(report, options) + "\n");
        }

        sealed class FiniteOrNull<T> : JsonConverter<T>
        {
            readonly Func<T, bool> finite;
            readonly Action<Utf8JsonWriter, T> write;

            public FiniteOrNull(Func<T, bool> finite, Action<Utf8JsonWriter, T> write)
            {
                this.finite = finite;
                this.write = write;
            }

            public override T Read(ref Utf8JsonReader reader, Type type, JsonSerializerOptions options) => throw new NotSupportedException("reports are written, not read");

            public override void Write(Utf8JsonWriter writer, T value, JsonSerializerOptions options)
            {
                if (finite(value)) write(writer, value);
                else writer.WriteNullValue();
            }
        }
    }
}
