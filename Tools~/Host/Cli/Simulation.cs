using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using Rill.Sph.Core;
using Rill.Sph.Host.Bodies;
using Rill.Sph.Host.Vulkan;

namespace Rill.Sph.Host.Cli
{
    /// <summary>One run of a scene: frames (or steps), timings and diagnostics along the way.</summary>
    public sealed class Simulation
    {
        public sealed class Sample
        {
            public long Step;
            public double Time;
            public FluidDiagnostics Diagnostics;
        }

        public string SceneName;
        public int Particles;
        /// <summary>With emitters or drains: the capacity, the live count at the end, and what came and went.</summary>
        public int Capacity, FinalParticles;
        public long Emitted, Drained, EmissionsSkipped;
        public long Steps;
        public double SimulatedSeconds;
        public double WallSeconds;
        /// <summary>CPU seconds the process spent over the steps (the driver's threads included, for lavapipe): steadier than wall time on a shared machine.</summary>
        public double CpuSeconds;
        public (double shortest, double longest) AdaptiveStepRange;
        /// <summary>Dfsph: mean iterations per substep of each solve, and the solves that stopped at MaxIterations.</summary>
        public (double density, double divergence, long atLimit) Iterations;
        /// <summary>The largest share of particles whose neighbours overflowed the neighbour list, over the samples.</summary>
        public double MaxListOverflowShare;
        public readonly List<double> StepMilliseconds = new List<double>();
        /// <summary>A run by frames (FluidSolver.Advance): how many, their wall time, and what each cost the CPU and the GPU.</summary>
        public long Frames;
        public readonly List<double> FrameMilliseconds = new List<double>();
        public double SubmissionsPerFrame, DispatchesPerFrame, WaitsInFrames, ThrottleWaitsPerFrame, IdleRoundsPerSubstep, SubstepsPerFrame;
        public double GivenUpSeconds;
        public long SolvesOutOfRounds;
        /// <summary>Why KernelMillisecondsPerStep is empty, when it is (VulkanComputeDevice.TimingProblem).</summary>
        public string TimingProblem;
        public Dictionary<string, double> KernelMillisecondsPerStep = new Dictionary<string, double>();
        public readonly List<Sample> History = new List<Sample>();
        public ParticleState FinalState;
        /// <summary>The rigid bodies (SceneFile.Loaded.Bodies) where the run left them.</summary>
        public List<FluidCollider> FinalBodies = new List<FluidCollider>();
        public FluidDiagnostics Final;
        public string Failure;

        /// <summary>The length of a frame of `./rill run`: a game at 60 frames per second.</summary>
        public const double FrameSeconds = 1.0 / 60;

        /// <summary>
        /// Runs the scene's duration in frames of FrameSeconds (FluidSolver.Advance: nothing inside a frame waits, one
        /// submission per frame), or, given steps, that many synchronous substeps (FluidSolver.Step, a diagnostic);
        /// samples the diagnostics about samples times and stops early on NaN. `observe` sees the solver before the
        /// first frame or step and after each one (the movie takes its frames there).
        /// </summary>
        public static Simulation Run(IComputeDevice device, SceneFile.Loaded scene, long? steps, int samples = 50, bool showProgress = true,
            Action<FluidSolver> observe = null)
        {
            // The CPU device runs each job when it is read: it has no queue to flush or wait on, and times no kernel.
            var vulkan = device as VulkanComputeDevice;
            var result = new Simulation { SceneName = scene.Name };
            using var solver = new FluidSolver(device, scene.Scene);
            result.Particles = solver.ParticleCount;
            RigidBodies bodies = scene.Bodies.Count == 0 ? null : new RigidBodies(solver, scene.Bodies.Select(b => b.Collider).ToArray(),
                scene.Bodies.Select(b => Body(scene.Scene.Colliders[b.Collider], b)).ToArray());
            FluidSettings settings = solver.Settings;
            bool byFrames = steps == null;
            long planned = steps ?? Math.Max(1, (long)Math.Ceiling(scene.Duration / FrameSeconds - 1e-9));
            long sampleEvery = Math.Max(1, planned / Math.Max(samples, 1));
            var progress = new Progress(byFrames ? "frame" : "step", planned);

            observe?.Invoke(solver);
            vulkan?.Wait();
            vulkan?.ResetTimings();
            long submissions = Submissions(device), dispatches = Dispatches(device), waitsInFrames = 0, throttleWaits = 0;
            var wall = Stopwatch.StartNew();
            TimeSpan cpuBefore = Process.GetCurrentProcess().TotalProcessorTime;
            var clock = new Stopwatch();
            for (long s = 1; s <= planned; s++)
            {
                clock.Restart();
                if (byFrames)
                {
                    long before = Waits(device);
                    if (bodies != null)
                        bodies.Advance(FrameSeconds);
                    else
                        solver.Advance(FrameSeconds);
                    waitsInFrames += Waits(device) - before;
                    // The end of a frame: sent without a wait, unless the ring of submissions is full (the GPU is behind).
                    before = Waits(device);
                    vulkan?.Flush();
                    throttleWaits += Waits(device) - before;
                    result.FrameMilliseconds.Add(clock.Elapsed.TotalMilliseconds);
                }
                else
                {
                    if (bodies != null)
                        bodies.Step();
                    else
                        solver.Step();
                    result.StepMilliseconds.Add(clock.Elapsed.TotalMilliseconds);
                }
                if (bodies?.Failure != null)
                {
                    result.Failure = bodies.Failure;
                    break;
                }
                observe?.Invoke(solver);

                if (s % sampleEvery == 0 || s == planned)
                {
                    double time = solver.SimulatedTime;
                    FluidDiagnostics d = FluidDiagnostics.Measure(solver.ReadState(), settings, solver.Container);
                    if (solver.ParticleCount > 0)
                        result.MaxListOverflowShare = Math.Max(result.MaxListOverflowShare, (double)solver.NeighbourListOverflows() / solver.ParticleCount);
                    result.History.Add(new Sample { Step = s, Time = time, Diagnostics = d });
                    if (showProgress)
                        progress.Report(s, $"t = {time:0.000} s, " + (byFrames
                            ? $"{Median(result.FrameMilliseconds):0.00} ms/frame"
                            : $"{Median(result.StepMilliseconds):0.00} ms/step"));
                    if (d.NanCount > 0)
                    {
                        result.Failure = $"{d.NanCount} particles have a NaN or infinite value at {(byFrames ? "frame" : "step")} {s} (t = {time:0.####} s)";
                        break;
                    }
                    // Finite but meaningless: a particle that crosses the whole container in one step has left any physics behind.
                    double across = solver.Container.Size.Length();
                    if (d.MaxSpeed * settings.TimeStep > across)
                    {
                        result.Failure = $"the fluid blew up at {(byFrames ? "frame" : "step")} {s} (t = {time:0.####} s): a particle at {d.MaxSpeed:G3} m/s crosses the container ({across:G3} m) in less than a step ({settings.TimeStep} s)";
                        break;
                    }
                }
            }
            result.WallSeconds = wall.Elapsed.TotalSeconds;
            result.CpuSeconds = (Process.GetCurrentProcess().TotalProcessorTime - cpuBefore).TotalSeconds;
            solver.Synchronize();
            result.Steps = solver.StepCount;
            result.SimulatedSeconds = solver.SimulatedTime;
            result.AdaptiveStepRange = solver.AdaptiveStepRange;
            result.Iterations = solver.MeanIterations;
            if (byFrames)
            {
                long frames = result.FrameMilliseconds.Count;
                result.Frames = frames;
                FrameReport r = solver.LatestReport;
                result.SubmissionsPerFrame = (double)(Submissions(device) - submissions) / Math.Max(frames, 1);
                result.DispatchesPerFrame = (double)(Dispatches(device) - dispatches) / Math.Max(frames, 1);
                result.WaitsInFrames = waitsInFrames;
                result.ThrottleWaitsPerFrame = (double)throttleWaits / Math.Max(frames, 1);
                result.SubstepsPerFrame = (double)result.Steps / Math.Max(frames, 1);
                result.GivenUpSeconds = r?.GivenUp ?? 0;
                result.SolvesOutOfRounds = solver.SolvesOutOfRounds;
                result.IdleRoundsPerSubstep = solver.IdleRoundsPerSubstep;
                // Per substep, at the frames' mean substeps: what a frame's wall time comes to per substep.
                foreach (double ms in result.FrameMilliseconds)
                    result.StepMilliseconds.Add(ms / Math.Max(result.SubstepsPerFrame, 1e-9));
            }
            result.TimingProblem = vulkan != null ? vulkan.TimingProblem : "the CPU device does not time its kernels";
            result.KernelMillisecondsPerStep = vulkan != null
                ? vulkan.Timings.ToDictionary(t => t.Key, t => t.Value.Milliseconds / Math.Max(result.Steps, 1))
                : new Dictionary<string, double>();
            result.FinalState = solver.ReadState();
            result.Capacity = solver.Capacity;
            result.FinalParticles = solver.ParticleCount;
            result.Emitted = solver.Emitted;
            result.Drained = solver.Drained;
            result.EmissionsSkipped = solver.EmissionsSkipped;
            result.Final = FluidDiagnostics.Measure(result.FinalState, settings, solver.Container);
            for (int k = 0; k < (bodies?.Count ?? 0); k++)
                result.FinalBodies.Add(bodies[k].Collider);
            return result;
        }

        static long Submissions(IComputeDevice device) => (device as VulkanComputeDevice)?.SubmissionCount ?? 0;
        static long Waits(IComputeDevice device) => (device as VulkanComputeDevice)?.Waits ?? 0;
        static long Dispatches(IComputeDevice device) => device is VulkanComputeDevice v ? v.Dispatches : ((BurstComputeDevice)device).Dispatches;

        static RigidBody Body(FluidCollider shape, SceneFile.Body body)
        {
            RigidBody b = RigidBody.Solid(shape, body.Mass);
            b.FreezeRotation = body.FreezeRotation;
            return b;
        }

        public static double Median(List<double> values) => Percentile(values, 0.5);

        public static double Percentile(List<double> values, double q)
        {
            if (values.Count == 0) return 0;
            var sorted = values.OrderBy(v => v).ToList();
            double at = q * (sorted.Count - 1);
            int lo = (int)Math.Floor(at), hi = (int)Math.Ceiling(at);
            return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - lo);
        }
    }
}
