using System;
using System.Diagnostics;
using System.Linq;
using Rill.Sph.Core;
using Rill.Sph.Host.Cli;

namespace Rill.Sph.CpuBench
{
    /// <summary>
    /// `dotnet run --project Tools~/CpuBench -c Release -- [burst|device] N,N,...`: ms per substep of the CPU path,
    /// BurstFluidSolver (burst) or FluidSolver on BurstComputeDevice (device), on the
    /// dam-break sample refilled to N particles (Bench.Resized, h = 2 spacings), Dfsph with FluidSettings.Water's
    /// defaults and the counting sort, after warm-up substeps; prints the median and the spread of single substeps.
    /// </summary>
    public static class Program
    {
        const int WarmUp = 5, Measured = 20;

        public static int Main(string[] args)
        {
            string solver = args.Length > 0 ? args[0] : "burst";
            int[] sizes = (args.Length > 1 ? args[1] : "16384,32768").Split(',').Select(int.Parse).ToArray();
            SceneFile.Loaded sample = SceneFile.Load(Commands.SamplePath("dam-break.json"));
            Console.WriteLine($"{solver}: dam-break sample, Dfsph (Water), counting sort, {Measured} substeps after {WarmUp}; {Environment.ProcessorCount} cores; load {Load()}");
            foreach (int target in sizes)
            {
                FluidScene scene = Bench.Resized(sample.Scene, target, 2.0);
                scene.Settings = FluidSettings.Water(scene.Settings.ParticleSpacing);
                Func<int, double[]> run = solver switch
                {
                    "burst" => n => TimeBurst(scene, n),
                    "device" => n => TimeDevice(scene, n),
                    _ => throw new ArgumentException($"solver {solver}: must be burst or device"),
                };
                double[] ms = run(Measured);
                Array.Sort(ms);
                Console.WriteLine($"{target,6} particles: {ms[ms.Length / 2],8:0.00} ms/substep (median; p10 {ms[ms.Length / 10]:0.00}, p90 {ms[ms.Length * 9 / 10]:0.00}); load {Load()}");
            }
            return 0;
        }

        static double[] TimeBurst(FluidScene scene, int n)
        {
            using var burst = new BurstFluidSolver(scene);
            burst.Step(WarmUp);
            var ms = new double[n];
            for (int i = 0; i < n; i++)
            {
                var clock = Stopwatch.StartNew();
                burst.Step();
                ms[i] = clock.Elapsed.TotalMilliseconds;
            }
            return ms;
        }

        /// <summary>FluidSolver on BurstComputeDevice; each substep ends when its last job has run (Synchronize).</summary>
        static double[] TimeDevice(FluidScene scene, int n)
        {
            using var device = new BurstComputeDevice();
            using var solver = new FluidSolver(device, scene);
            solver.Step(WarmUp);
            solver.Synchronize();
            var ms = new double[n];
            for (int i = 0; i < n; i++)
            {
                var clock = Stopwatch.StartNew();
                solver.Step();
                solver.Synchronize();
                ms[i] = clock.Elapsed.TotalMilliseconds;
            }
            return ms;
        }

        static string Load() => System.IO.File.ReadAllText("/proc/loadavg").Split(' ')[0];
    }
}
