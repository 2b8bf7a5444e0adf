using System;
using System.Linq;
using System.Numerics;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    public class ScratchDebug
    {
        [Test]
        public void Debug()
        {
            var scene = new FluidScene { Container = new Box(Vector3.Zero, new Vector3(0.2f, 0.3f, 0.1f)) };
            scene.Settings.ParticleSpacing = 0.01f; scene.Settings.SmoothingRadius = 0.02f; scene.Settings.TimeStep = float.Parse(System.Environment.GetEnvironmentVariable("DT") ?? "0.005"); scene.Settings.Dfsph.WarmStart = float.Parse(System.Environment.GetEnvironmentVariable("WS") ?? "0.5"); scene.Settings.Dfsph.DivergenceSolve = System.Environment.GetEnvironmentVariable("NODIV") == null;
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.1f, 0.1f, 0.1f))));
            using var solver = new FluidSolver(Gpu.Device, scene);
            for (int s = 0; s < 20; s++)
            {
                solver.Step();
                var st = solver.ReadState();
                var d = FluidDiagnostics.Measure(st, scene.Settings, scene.Container);
                var it = solver.LastIterations;
                int argmax = Enumerable.Range(0, st.Count).OrderByDescending(i => st.Velocities[i].Length()).First();
                TestContext.Progress.WriteLine($"{s} t={solver.SimulatedTime:0.0000} div {it.Divergence} {it.DivergenceError:G3} dens {it.Density} {it.DensityError:G3} vmax {d.MaxSpeed:0.###} at {st.Positions[argmax]} comp {d.MeanCompression:G3} max {d.MaxCompression:G3} pen {d.Penetrations}");
            }
        }
    }
}
