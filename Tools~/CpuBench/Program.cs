using System;
using System.Diagnostics;
using System.Linq;
using Rill.Sph.Core;
using Rill.Sph.Host.Cli;

namespace Rill.Sph.CpuBench
{
    /// <summary>
    /// `dotnet run --project Tools~/CpuBench -c Release -- N,N,...`: ms per substep of FluidSolver on BurstComputeDevice
    /// (what the Burst backend runs), on the Unity stand-ins of Tools~/UnityRuntime (plain .NET, not Burst), on the
    /// dam-break sample refilled to N particles (Bench.Resized, h = 2 spacings), Dfsph with FluidSettings.Water's
    /// defaults and the counting sort, after warm-up substeps; prints the median and the spread of single substeps.
    /// </summary>
    public static class Program
    {
        const int WarmUp = 5, Measured = 20;

        public static int Main(string[] args)
        {
            int[] sizes = (args.Length > 0 ? args[0] : "16384,32768").Split(',').Select(int.Parse).ToArray();
            SceneFile.Loaded sample = SceneFile.Load(Commands.SamplePath("dam-break.json"));
            Console.WriteLine($"CPU device: dam-break sample, Dfsph (Water), counting sort, {Measured} substeps after {WarmUp}; {Environment.ProcessorCount} cores; load {Load()}");
            foreach (int target in sizes)
            {
                FluidScene scene = Bench.Resized(sample.Scene, target, 2.0);
                scene.Settings = FluidSettings.Water(scene.Settings.ParticleSpacing);
                double[] ms = Time(scene, Measured);
                Array.Sort(ms);
                Console.WriteLine($"{target,6} particles: {ms[ms.Length / 2],8:0.00} ms/substep (median; p10 {ms[ms.Length / 10]:0.00}, p90 {ms[ms.Length * 9 / 10]:0.00}); load {Load()}");
            }
            return 0;
        }

        /// <summary>FluidSolver on BurstComputeDevice; each substep ends when its last job has run (Synchronize).</summary>
        static double[] Time(FluidScene scene, int n)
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
