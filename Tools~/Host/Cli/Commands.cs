using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using Rill.Sph.Core;
using Rill.Sph.Host.Graphics;
using Rill.Sph.Host.Vulkan;

namespace Rill.Sph.Host.Cli
{
    /// <summary>
    /// The `rill` commands that run on a Vulkan device. Exit codes: 0 success; 1 the machine lacks something (a
    /// Vulkan device, a tool) or rill failed (an internal error); 2 an invalid scene, mesh, option, environment
    /// variable or output path, named; 3 the simulation blew up (fluid or body), report.json written all the same.
    /// Execute is the one place where a failure becomes its message and exit code: no stack trace reaches the user.
    /// </summary>
    public static class Commands
    {
        /// <summary>The most steps a run may plan (--steps, or a scene's duration over its time step).</summary>
        public const long MaxSteps = 10_000_000;
        /// <summary>The most frames a movie may plan: each is a PNG on disk until the WebP is encoded.</summary>
        public const int MaxFrames = 3600;

        public const string Usage =
            "usage: rill demo [--full] [--out DIR] [--seconds S]\n" +
            "       rill run SCENE.json [--steps N] [--out DIR] [--dump] [--movie [--mode spheres|surface]] [--device vulkan|cpu]\n" +
            "       rill bench [--out DIR] [--steps N] [--sizes N,N,...] [--method muller2003|wcsph|dfsph] [--sort counting|bitonic|both] [--neighbour-list on|off]\n" +
            "       rill bench --render [--out DIR] [--frames N] [--sizes N,N,...] [--resolution WxH]\n" +
            "       rill validate [--out DIR] [--small] [--sweep] [--convergence] [--scene-s SCENE.json] [--only GROUP,...] [--device vulkan|cpu] [--compare-devices]\n";

        public static int Execute(string[] args, TextWriter stdout, TextWriter stderr)
        {
            try
            {
                if (args.Length == 0) throw new CommandLineException("no command given");
                var options = new Options(args.Skip(1));
                switch (args[0])
                {
                    case "run": return Run(options, stdout);
                    case "demo": return Demo(options, stdout);
                    case "bench": return Bench.Run(options, stdout);
                    case "validate": return Validation.ValidateCommand.Run(options, stdout);
                    case "help": case "--help": case "-h": stdout.Write(Usage); return 0;
                    default: throw new CommandLineException($"unknown command '{args[0]}'");
                }
            }
            catch (Exception e)
            {
                Exception x = e is AggregateException a && a.InnerExceptions.Count == 1 ? a.InnerException : e;
                var (code, message) = x switch
                {
                    CommandLineException _ => (2, x.Message + "\n" + Usage.TrimEnd()),
                    UsageException _ => (2, x.Message),
                    FluidSettingsException _ => (2, x.Message),
                    // A path the checks could not foresee (a disk that filled, a folder removed mid-run): its message names it.
                    IOException _ => (2, x.Message),
                    UnauthorizedAccessException _ => (2, x.Message),
                    MachineException _ => (1, x.Message),
                    OutOfMemoryException _ => (1, "out of memory: " + x.Message),
                    _ => (1, $"internal error ({x.GetType().Name} in {x.TargetSite?.DeclaringType?.Name}.{x.TargetSite?.Name}): {x.Message}"),
                };
                try
                {
                    stderr.WriteLine("rill: " + message);
                }
                catch (IOException)
                {
                    // stderr itself is gone (a closed pipe): the exit code still tells.
                }
                return code;
            }
        }

        /// <summary>
        /// The Vulkan device of $RILL_DEVICE, or the best one. A RILL_DEVICE or RILL_VALIDATION that names nothing
        /// is an input error (2); a machine without Vulkan is a MachineException (1).
        /// </summary>
        public static VulkanComputeDevice OpenDevice()
        {
            try
            {
                return new VulkanComputeDevice();
            }
            catch (ArgumentException e)
            {
                throw new UsageException(e.Message);
            }
            catch (InvalidOperationException e)
            {
                string wanted = Environment.GetEnvironmentVariable("RILL_DEVICE");
                if (!string.IsNullOrEmpty(wanted))
                    throw new UsageException($"RILL_DEVICE = '{wanted}': {e.Message}; unset it for the best device there is");
                throw new MachineException(e.Message);
            }
        }

        /// <summary>
        /// --device: "vulkan" (the default), the device of OpenDevice(); "cpu", the CPU as a compute device
        /// (Runtime/Burst's BurstComputeDevice on the stand-ins of Tools~/UnityRuntime). Anything else is an input error (2).
        /// </summary>
        public static IComputeDevice OpenDevice(string name) => name switch
        {
            "vulkan" => OpenDevice(),
            "cpu" => new BurstComputeDevice(),
            _ => throw new CommandLineException($"--device = '{name}': must be vulkan or cpu"),
        };

        /// <summary>Waits until the device has run everything dispatched so far (for wall-clock timing).</summary>
        public static void Wait(IComputeDevice device)
        {
            if (device is VulkanComputeDevice vulkan) vulkan.Wait();
            else if (device is BurstComputeDevice cpu) cpu.Finish();
        }

        /// <summary>What kind of device it is, for the report: Vulkan's device type, or "CpuJobs".</summary>
        public static string DeviceType(IComputeDevice device) => device is VulkanComputeDevice vulkan ? vulkan.DeviceType.ToString() : "CpuJobs";

        static int Run(Options options, TextWriter stdout)
        {
            string scenePath = options.Positional(0, "SCENE.json");
            long? steps = options.Long("--steps", 1, MaxSteps);
            string outDir = options.String("--out") ?? "out/run";
            bool dump = options.Flag("--dump");
            bool movie = options.Flag("--movie");
            if (!movie && options.String("--mode") != null)
                throw new CommandLineException("--mode chooses how the movie is drawn: it needs --movie");
            RenderMode mode = Mode(options);
            string deviceName = options.String("--device") ?? "vulkan";
            if (deviceName != "vulkan" && deviceName != "cpu")
                throw new CommandLineException($"--device = '{deviceName}': must be vulkan or cpu");
            if (movie && deviceName != "vulkan")
                throw new CommandLineException($"--movie draws with Vulkan: it needs --device vulkan, not {deviceName}");
            options.ThrowIfUnused();

            SceneFile.Loaded scene = SceneFile.Load(scenePath);
            return Simulate(scene, steps, outDir, dump, stdout, movie: movie, mode: mode, deviceName: deviceName);
        }

        /// <summary>The sample that shows the splash in about a minute on a CPU (dam-break-demo.json) with
        /// its movie and still, or with --full the 16,000-particle dam break for its whole five seconds.</summary>
        static int Demo(Options options, TextWriter stdout)
        {
            string outDir = options.String("--out") ?? "out/demo";
            double? seconds = options.Double("--seconds", 1e-6, 1e6);
            bool full = options.Flag("--full");
            options.ThrowIfUnused();

            SceneFile.Loaded scene = SceneFile.Load(SamplePath(full ? "dam-break.json" : "dam-break-demo.json"));
            if (seconds != null) scene.Duration = seconds.Value;
            if (scene.Duration / scene.Scene.Settings.TimeStep > MaxSteps)
                throw new CommandLineException($"--seconds = {seconds}: at most {MaxSteps} steps of the sample's {scene.Scene.Settings.TimeStep} s");
            return Simulate(scene, null, outDir, dump: false, stdout, image: true, movie: !full);
        }

        public static string SamplePath(string file)
        {
            string shaders = ShaderCompiler.FindShaderDirectory();
            return Path.Combine(shaders, "..", "..", "Samples~", "DamBreak", file);
        }

        public static RenderMode Mode(Options options)
        {
            string mode = options.String("--mode") ?? "spheres";
            return mode switch
            {
                "spheres" => RenderMode.Spheres,
                "surface" => RenderMode.Surface,
                _ => throw new CommandLineException($"--mode = '{mode}': must be spheres or surface"),
            };
        }

        static int Simulate(SceneFile.Loaded scene, long? steps, string outDir, bool dump, TextWriter stdout, bool image = false, bool movie = false,
            RenderMode mode = RenderMode.Spheres, string deviceName = "vulkan")
        {
            // Everything the run will write is tried before it starts.
            OutputFolder output = OutputFolder.Prepare(outDir);
            string reportPath = output.File("report.json");
            string csvPath = dump ? output.File("particles.csv", "--dump") : null;
            string sidePath = image ? output.File("side.png") : null;
            string framesPath = null, moviePath = null, stillPath = null;
            int plannedFrames = 0;
            if (movie)
            {
                framesPath = output.Folder("frames", "--movie");
                moviePath = output.File("movie.webp", "--movie");
                stillPath = output.File("still.png", "--movie");
                double plannedSeconds = steps != null ? steps.Value * (double)scene.Scene.Settings.TimeStep : scene.Duration;
                double frames = 1 + Math.Round(plannedSeconds * Movie.FramesPerSecond);
                if (frames > MaxFrames)
                    throw new CommandLineException($"--movie: {frames:G4} frames planned ({plannedSeconds:G4} simulated s at {Movie.FramesPerSecond} per s): at most {MaxFrames}; fewer --steps or a shorter duration");
                plannedFrames = (int)frames;
            }
            using IComputeDevice device = OpenDevice(deviceName);
            stdout.WriteLine($"device: {device.Name} ({DeviceType(device)})");
            foreach (string bake in scene.Bakes)
                stdout.WriteLine("mesh " + bake);
            FluidSettings settings = scene.Scene.Settings;
            stdout.WriteLine($"scene: {scene.Name}, {ParticleLattice.Count(scene.Scene)} particles, " + (steps != null
                ? $"{steps} steps" : settings.AdaptiveTimeStep
                ? $"{scene.Duration} s in adaptive steps of at most {settings.TimeStep} s"
                : $"{scene.Duration} s in steps of {settings.TimeStep} s"));

            Movie recorder = null;
            Action<FluidSolver> observe = null;
            if (movie)
            {
                recorder = new Movie((VulkanComputeDevice)device, scene, mode, framesPath, plannedFrames);
                double nextFrame = 0;
                observe = solver =>
                {
                    // The clock of a fixed step is exact; frames fall on the first step at or past each 1/30 s.
                    if (solver.SimulatedTime < nextFrame - 1e-9) return;
                    recorder.Capture(solver, settings.ParticleSpacing);
                    nextFrame += 1.0 / Movie.FramesPerSecond;
                };
            }
            Simulation run;
            using (recorder)
            {
                run = Simulation.Run(device, scene, steps, showProgress: !movie, observe: observe);
                if (recorder != null)
                {
                    recorder.Encode(moviePath, stillPath);
                    stdout.WriteLine($"movie: {recorder.Frames} frames at {Movie.FramesPerSecond} per simulated second, {recorder.RenderSeconds:0.#} s to draw and write; " +
                                     $"still at t = {recorder.StillTime:0.00} s (the water highest on the far wall)");
                }
            }
            Report.Write(reportPath, Report.Build(run, device, scene.Scene));
            if (dump) WriteCsv(csvPath, run.FinalState, scene.Scene.Settings);
            if (image) SideView.Save(sidePath, run.FinalState, scene.Scene.Container);

            FluidDiagnostics d = run.Final;
            stdout.WriteLine($"simulated {run.SimulatedSeconds:0.###} s in {run.WallSeconds:0.#} s wall ({run.CpuSeconds:0.#} s CPU): " +
                             $"{Simulation.Median(run.StepMilliseconds):0.00} ms/step median " +
                             $"(p10 {Simulation.Percentile(run.StepMilliseconds, 0.1):0.00}, p90 {Simulation.Percentile(run.StepMilliseconds, 0.9):0.00})");
            stdout.WriteLine($"density error mean {100 * d.MeanDensityError:0.##}% max {100 * d.MaxDensityError:0.##}%, " +
                             $"max speed {d.MaxSpeed:0.###} m/s, kinetic energy {d.KineticEnergy:0.####} J, " +
                             $"centre of mass ({d.CenterOfMass.X:0.###}, {d.CenterOfMass.Y:0.###}, {d.CenterOfMass.Z:0.###}) m");
            stdout.WriteLine($"compression mean {100 * d.MeanCompression:0.###}% max {100 * d.MaxCompression:0.##}%, " +
                             $"penetrations {d.Penetrations} (fluid the safety clamp caught), spray contacts {d.SprayContacts}" +
                             (d.ColliderPenetrations + d.ColliderSprayContacts > 0 ? $"; inside colliders {d.ColliderPenetrations} and {d.ColliderSprayContacts}" : ""));
            if (scene.Scene.Emitters.Count + scene.Scene.Drains.Count > 0)
                stdout.WriteLine($"particles: {run.Particles} at the start + {run.Emitted} emitted - {run.Drained} drained = {run.FinalParticles} of capacity {run.Capacity}" +
                                 (run.EmissionsSkipped > 0 ? $"; {run.EmissionsSkipped} emissions skipped, the capacity full" : ""));
            if (run.Iterations.density > 0)
                stdout.WriteLine($"Dfsph iterations per step: {run.Iterations.density:0.##} density, {run.Iterations.divergence:0.##} divergence" +
                                 (run.Iterations.atLimit > 0 ? $", {run.Iterations.atLimit} solves stopped at MaxIterations" : ""));
            if (run.Frames > 0)
                stdout.WriteLine($"frames: {run.Frames} of {1000 * Simulation.FrameSeconds:0.##} ms, {Simulation.Median(run.FrameMilliseconds):0.00} ms wall median, " +
                                 $"{run.SubstepsPerFrame:0.##} substeps, {run.DispatchesPerFrame:0} dispatches and {run.SubmissionsPerFrame:0.##} submissions each; " +
                                 $"{run.WaitsInFrames} waits inside frames, {run.ThrottleWaitsPerFrame:0.##} at their ends (the GPU behind); " +
                                 $"{run.IdleRoundsPerSubstep:0.##} idle solver rounds per substep, {run.SolvesOutOfRounds} solves out of rounds, {run.GivenUpSeconds:0.####} s given up");
            stdout.WriteLine($"NaN particles: {d.NanCount}, outside the container: {d.OutsideCount}");
            stdout.WriteLine($"neighbour list: at most {100 * run.MaxListOverflowShare:0.##}% of particles overflowed it (their passes searched the cells)");
            foreach (var k in run.KernelMillisecondsPerStep.OrderByDescending(k => k.Value))
                stdout.WriteLine($"  {k.Key,-34} {k.Value,8:0.000} ms/step");
            if (run.TimingProblem != null)
                stdout.WriteLine($"kernel timings: none, {run.TimingProblem}");
            else if (run.KernelMillisecondsPerStep.Values.Sum() < 0.5 * Simulation.Median(run.StepMilliseconds))
                stdout.WriteLine($"warning: the kernel timings sum to {run.KernelMillisecondsPerStep.Values.Sum():0.00} ms of a {Simulation.Median(run.StepMilliseconds):0.00} ms step: " +
                                 "most of the step is not in them (the CPU's recording, waits, or timestamps that measure nothing)");
            stdout.WriteLine($"wrote {reportPath}" + (dump ? ", particles.csv" : "") + (image ? ", side.png" : "") + (movie ? ", movie.webp, still.png" : ""));

            if (run.Failure != null)
            {
                stdout.WriteLine("rill: the simulation failed: " + run.Failure);
                return 3;
            }
            return 0;
        }

        static void WriteCsv(string path, ParticleState state, FluidSettings settings)
        {
            var csv = new StringBuilder("id,x,y,z,vx,vy,vz,density,pressure\n");
            var c = CultureInfo.InvariantCulture;
            for (int i = 0; i < state.Count; i++)
            {
                var p = state.Positions[i];
                var v = state.Velocities[i];
                float rho = state.Densities[i];
                float pressure = state.Pressures[i];
                csv.Append(string.Format(c, "{0},{1:R},{2:R},{3:R},{4:R},{5:R},{6:R},{7:R},{8:R}\n", state.Ids[i], p.X, p.Y, p.Z, v.X, v.Y, v.Z, rho, pressure));
            }
            File.WriteAllText(path, csv.ToString());
        }
    }

    /// <summary>A problem with the command line itself: exit code 2, with the usage.</summary>
    public sealed class CommandLineException : Exception
    {
        public CommandLineException(string message) : base(message) { }
    }

    /// <summary>The machine lacks what rill needs (a Vulkan device, a tool): exit code 1.</summary>
    public sealed class MachineException : Exception
    {
        public MachineException(string message) : base(message) { }
    }

    /// <summary>--name value options and positional arguments; each must be used, or it is an error; none may be given twice.</summary>
    public sealed class Options
    {
        readonly List<string> positional = new List<string>();
        readonly Dictionary<string, string> named = new Dictionary<string, string>();
        readonly HashSet<string> used = new HashSet<string>();
        static readonly HashSet<string> Flags = new HashSet<string> { "--dump", "--small", "--sweep", "--convergence", "--movie", "--full", "--render", "--compare-devices" };

        public Options(IEnumerable<string> args)
        {
            var list = args.ToList();
            for (int i = 0; i < list.Count; i++)
            {
                string a = list[i];
                if (!a.StartsWith("--")) { positional.Add(a); continue; }
                if (named.ContainsKey(a)) throw new CommandLineException($"option {a} is given twice");
                if (Flags.Contains(a)) { named[a] = "true"; continue; }
                if (i + 1 >= list.Count) throw new CommandLineException($"option {a} needs a value");
                named[a] = list[++i];
            }
        }

        public string Positional(int index, string what)
        {
            used.Add("#" + index);
            if (index >= positional.Count) throw new CommandLineException($"missing {what}");
            return positional[index];
        }

        public bool Flag(string name) { used.Add(name); return named.ContainsKey(name); }

        public string String(string name)
        {
            used.Add(name);
            return named.TryGetValue(name, out string v) ? v : null;
        }

        public long? Long(string name, long min, long max)
        {
            string v = String(name);
            if (v == null) return null;
            if (!long.TryParse(v, NumberStyles.Integer, CultureInfo.InvariantCulture, out long n) || n < min || n > max)
                throw new CommandLineException($"{name} = '{v}': must be an integer in [{min}, {max}]");
            return n;
        }

        public double? Double(string name, double min, double max)
        {
            string v = String(name);
            if (v == null) return null;
            if (!double.TryParse(v, NumberStyles.Float, CultureInfo.InvariantCulture, out double x) || !(x >= min && x <= max))
                throw new CommandLineException($"{name} = '{v}': must be a number in [{min}, {max}]");
            return x;
        }

        public void ThrowIfUnused()
        {
            foreach (string name in named.Keys)
                if (!used.Contains(name)) throw new CommandLineException($"unknown option {name}");
            for (int i = 0; i < positional.Count; i++)
                if (!used.Contains("#" + i)) throw new CommandLineException($"unexpected argument '{positional[i]}'");
        }
    }
}
