using System;
using System.IO;
using System.Text.Json;
using NUnit.Framework;
using Rill.Sph.Host.Cli;

namespace Rill.Sph.Tests.Host
{
    public class CliTests
    {
        string dir;

        [SetUp]
        public void CreateFolder()
        {
            dir = Path.Combine(Path.GetTempPath(), "rill-cli-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(dir);
        }

        [TearDown]
        public void DeleteFolder() => Directory.Delete(dir, recursive: true);

        const string Valid = @"{
  ""container"": { ""min"": [0, 0, 0], ""max"": [0.4, 0.4, 0.4] },
  ""blocks"": [ { ""min"": [0, 0, 0], ""max"": [0.1, 0.1, 0.1] } ],
  ""settings"": { ""method"": ""muller2003"", ""adaptiveTimeStep"": false, ""viscosity"": 10, ""timeStep"": 0.0004, ""particleSpacing"": 0.02, ""smoothingRadius"": 0.034 }
}";

        (int code, string stdout, string stderr) Rill(params string[] args)
        {
            var stdout = new StringWriter();
            var stderr = new StringWriter();
            int code = Commands.Execute(args, stdout, stderr);
            return (code, stdout.ToString(), stderr.ToString());
        }

        string SceneFile(string json)
        {
            string path = Path.Combine(dir, "scene.json");
            File.WriteAllText(path, json);
            return path;
        }

        [TestCase("{ \"container\": ", "not valid JSON")]
        [TestCase("[1, 2]", "'scene' must be an object")]
        [TestCase("{ }", "'container' is required")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1] } }", "'container.max' must be an array of 3 numbers")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"blocs\": [] }", "unknown field 'blocs'")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"settings\": { \"timeStep\": \"fast\" } }", "'settings.timeStep' must be a number")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] } }", "particle count = 0")]
        [TestCase("{ \"container\": { \"min\": [1, 0, 0], \"max\": [0, 1, 1] }, \"particles\": [ { \"position\": [0.5, 0.5, 0.5] } ] }", "Container = ")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"particles\": [ { \"position\": [0.5, 0.5, 0.5] } ], \"settings\": { \"timeStep\": -1, \"stiffness\": 0 } }", "TimeStep = -1")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"blocks\": [ { \"min\": [0.5, 0.5, 0.5], \"max\": [1.5, 1, 1] } ] }", "Blocks[0] = ")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"particles\": [ { \"position\": [0.5, 0.5, 0.5] } ], \"duration\": 0 }", "duration = 0")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"particles\": [ { \"position\": [0.1, 0.1, 0.1] } ], \"colliders\": [ { \"shape\": \"cone\", \"center\": [0.5, 0.5, 0.5] } ] }", "'colliders[0].shape' = 'cone'")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"particles\": [ { \"position\": [0.1, 0.1, 0.1] } ], \"colliders\": [ { \"shape\": \"sphere\", \"center\": [0.5, 0.5, 0.5], \"radius\": 0.1, \"halfSize\": [1, 1, 1] } ] }", "'colliders[0].halfSize' is not a field of a sphere")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"particles\": [ { \"position\": [0.1, 0.1, 0.1] } ], \"colliders\": [ { \"shape\": \"capsule\", \"center\": [0.5, 0.5, 0.5], \"radius\": -0.1, \"halfLength\": 0.2 } ] }", "Colliders[0].Radius = -0.1")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"particles\": [ { \"position\": [0.1, 0.1, 0.1] } ], \"colliders\": [ { \"shape\": \"box\", \"center\": [0.5, 0.5, 0.5] } ] }", "'colliders[0].halfSize' is required")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"particles\": [ { \"position\": [0.1, 0.1, 0.1] } ], \"colliders\": [ { \"shape\": \"sphere\", \"center\": [0.5, 0.5, 0.5], \"radius\": 0.1, \"density\": 0 } ] }", "'colliders[0].density' = 0")]
        [TestCase("{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"particles\": [ { \"position\": [0.1, 0.1, 0.1] } ], \"colliders\": [ { \"shape\": \"sphere\", \"center\": [0.5, 0.5, 0.5], \"radius\": 0.1, \"density\": 500 } ], \"settings\": { \"method\": \"wcsph\" } }", "Colliders[0].ReportsForce = true with Method Wcsph")]
        public void AnInvalidSceneExitsWithTwoAndNamesTheProblem(string json, string message)
        {
            var (code, _, stderr) = Rill("run", SceneFile(json), "--out", dir);
            Assert.That(code, Is.EqualTo(2));
            Assert.That(stderr, Does.Contain(message));
        }

        [Test]
        public void AllProblemsOfASceneAreListed()
        {
            var (code, _, stderr) = Rill("run", SceneFile(
                "{ \"container\": { \"min\": [0, 0, 0], \"max\": [1, 1, 1] }, \"particles\": [ { \"position\": [0.5, 0.5, 0.5] } ], " +
                "\"settings\": { \"timeStep\": -1, \"stiffness\": 0, \"restitution\": 3 } }"), "--out", dir);
            Assert.That(code, Is.EqualTo(2));
            Assert.That(stderr, Does.Contain("TimeStep = -1").And.Contain("Stiffness = 0").And.Contain("Restitution = 3"));
        }

        [TestCase("run")]
        [TestCase("run", "missing.json")]
        [TestCase("frobnicate")]
        [TestCase("run", "SCENE", "--steps", "-3")]
        [TestCase("run", "SCENE", "--colour", "blue")]
        [TestCase("bench", "--sizes", "10,abc")]
        [TestCase("bench", "--render", "--resolution", "1920x")]
        [TestCase("run", "SCENE", "--movie", "--mode", "blobs")]
        public void BadCommandLinesExitWithTwo(params string[] args)
        {
            string scene = SceneFile(Valid);
            for (int i = 0; i < args.Length; i++) if (args[i] == "SCENE") args[i] = scene;
            var (code, _, stderr) = Rill(args);
            Assert.That(code, Is.EqualTo(2));
            Assert.That(stderr, Does.StartWith("rill: "));
        }

        // A small Dfsph block on the CPU device and on Vulkan: the same report, up to rounding, and the CPU device named.
        [Test]
        public void RunOnTheCpuDeviceMatchesVulkan()
        {
            string scene = SceneFile(
                "{ \"container\": { \"min\": [0, 0, 0], \"max\": [0.2, 0.2, 0.1] }, \"blocks\": [ { \"min\": [0, 0, 0], \"max\": [0.1, 0.12, 0.1] } ], " +
                "\"settings\": { \"method\": \"dfsph\", \"particleSpacing\": 0.02, \"smoothingRadius\": 0.04 } }");
            var reports = new System.Collections.Generic.Dictionary<string, JsonElement>();
            foreach (string device in new[] { "cpu", "vulkan" })
            {
                var (code, stdout, stderr) = Rill("run", scene, "--steps", "4", "--device", device, "--out", dir);
                Assert.That(code, Is.EqualTo(0), stderr);
                using var report = JsonDocument.Parse(File.ReadAllText(Path.Combine(dir, "report.json")));
                reports[device] = report.RootElement.Clone();
            }
            Assert.That(reports["cpu"].GetProperty("deviceType").GetString(), Is.EqualTo("CpuJobs"));
            Assert.That(reports["vulkan"].GetProperty("deviceType").GetString(), Is.Not.EqualTo("CpuJobs"));
            double cpuTime = reports["cpu"].GetProperty("simulatedSeconds").GetDouble(), gpuTime = reports["vulkan"].GetProperty("simulatedSeconds").GetDouble();
            Assert.That(cpuTime, Is.GreaterThan(0));
            Assert.That(cpuTime, Is.EqualTo(gpuTime).Within(1e-5 * gpuTime));
        }

        [Test]
        public void AnUnknownDeviceIsNamed()
        {
            var (code, _, stderr) = Rill("run", Path.Combine(PackageRoot.Path, "Samples~/DamBreak/dam-break-demo.json"), "--device", "tpu", "--out", dir);
            Assert.That(code, Is.EqualTo(2));
            Assert.That(stderr, Does.Contain("--device = 'tpu'").And.Contain("vulkan or cpu"));
        }

        [Test]
        public void TheFloatingCrateSampleMovesItsBodies()
        {
            string scene = Path.Combine(PackageRoot.Path, "Samples~/FloatingCrate/floating-crate.json");
            var (code, _, stderr) = Rill("run", scene, "--steps", "30", "--out", dir);
            Assert.That(code, Is.EqualTo(0), stderr);
            using var report = JsonDocument.Parse(File.ReadAllText(Path.Combine(dir, "report.json")));
            JsonElement bodies = report.RootElement.GetProperty("bodies");
            Assert.That(bodies.GetArrayLength(), Is.EqualTo(2));
            // Let go above the water, both fall.
            foreach (JsonElement body in bodies.EnumerateArray())
                Assert.That(body.GetProperty("velocity")[1].GetDouble(), Is.LessThan(0));
        }

        [TestCase("Samples~/Staircase/staircase.json")]
        [TestCase("Samples~/Fountain/fountain.json")]
        [TestCase("Samples~/Bowl/bowl.json")]
        public void TheColliderSamplesAreValidScenes(string path)
        {
            var (code, _, stderr) = Rill("run", Path.Combine(PackageRoot.Path, path), "--steps", "2", "--out", dir);
            Assert.That(code, Is.EqualTo(0), stderr);
        }

        [Test]
        public void TheCollidersSampleRuns()
        {
            string scene = Path.Combine(PackageRoot.Path, "Samples~/Colliders/pour-on-colliders.json");
            var (code, stdout, stderr) = Rill("run", scene, "--steps", "20", "--out", dir);
            Assert.That(code, Is.EqualTo(0), stderr);
            Assert.That(stdout, Does.Contain("NaN particles: 0"));
            using var report = JsonDocument.Parse(File.ReadAllText(Path.Combine(dir, "report.json")));
            JsonElement d = report.RootElement.GetProperty("diagnostics");
            Assert.That(d.GetProperty("colliderPenetrations").GetInt64(), Is.Zero);
        }

        [Test]
        public void RunWritesTheReportAndTheParticles()
        {
            var (code, stdout, stderr) = Rill("run", SceneFile(Valid), "--steps", "20", "--out", dir, "--dump");
            Assert.That(code, Is.EqualTo(0), stderr);
            Assert.That(stdout, Does.Contain("NaN particles: 0"));

            using var report = JsonDocument.Parse(File.ReadAllText(Path.Combine(dir, "report.json")));
            JsonElement r = report.RootElement;
            Assert.That(r.GetProperty("particles").GetInt32(), Is.EqualTo(125));
            Assert.That(r.GetProperty("steps").GetInt32(), Is.EqualTo(20));
            Assert.That(r.GetProperty("simulatedSeconds").GetDouble(), Is.EqualTo(20 * 4e-4).Within(1e-6));
            Assert.That(r.GetProperty("device").GetString(), Is.Not.Empty);
            Assert.That(r.GetProperty("msPerStep").GetProperty("median").GetDouble(), Is.GreaterThan(0));
            Assert.That(r.GetProperty("kernelMsPerStep").GetProperty("Density.ComputeDensity").GetDouble(), Is.GreaterThan(0));
            JsonElement d = r.GetProperty("diagnostics");
            Assert.That(d.GetProperty("nanCount").GetInt32(), Is.EqualTo(0));
            Assert.That(d.GetProperty("outsideCount").GetInt32(), Is.EqualTo(0));
            Assert.That(d.GetProperty("maxSpeed").GetDouble(), Is.GreaterThan(0));

            string[] csv = File.ReadAllLines(Path.Combine(dir, "particles.csv"));
            Assert.That(csv[0], Is.EqualTo("id,x,y,z,vx,vy,vz,density,pressure"));
            Assert.That(csv.Length, Is.EqualTo(126));
        }

        [Test]
        public void RunWritesAMovieAndAStill()
        {
            string scene = SceneFile(Valid.Replace("\"settings\"", "\"camera\": { \"resolution\": [64, 48], \"subdivisions\": 0 },\n  \"settings\""));
            var (code, stdout, stderr) = Rill("run", scene, "--steps", "100", "--out", dir, "--movie");
            Assert.That(code, Is.EqualTo(0), stderr);
            // 100 steps of 0.4 ms are 0.04 s: frames at 0, 1/30 s.
            Assert.That(stdout, Does.Contain("movie: 2 frames at 30 per simulated second"));
            byte[] movie = File.ReadAllBytes(Path.Combine(dir, "movie.webp"));
            Assert.That(System.Text.Encoding.ASCII.GetString(movie, 0, 4) + System.Text.Encoding.ASCII.GetString(movie, 8, 4), Is.EqualTo("RIFFWEBP"));
            byte[] still = File.ReadAllBytes(Path.Combine(dir, "still.png"));
            Assert.That(still[1..4], Is.EqualTo(System.Text.Encoding.ASCII.GetBytes("PNG")));
        }

        [TestCase("{ \"fieldOfView\": 0 }", "'camera.fieldOfView' = 0")]
        [TestCase("{ \"resolution\": [8, 8] }", "'camera.resolution' = [8, 8]")]
        [TestCase("{ \"subdivisions\": 4 }", "'camera.subdivisions' = 4")]
        [TestCase("{ \"position\": [1, 1, 1], \"target\": [1, 1, 1] }", "the same point")]
        [TestCase("{ \"zoom\": 2 }", "unknown field 'zoom' in 'camera'")]
        public void AnInvalidCameraExitsWithTwoAndNamesTheProblem(string camera, string message)
        {
            var (code, _, stderr) = Rill("run", SceneFile(Valid.Replace("\"settings\"", $"\"camera\": {camera},\n  \"settings\"")), "--out", dir);
            Assert.That(code, Is.EqualTo(2));
            Assert.That(stderr, Does.Contain(message));
        }

        // Emitters and drains: each bad value is named with its field.
        [TestCase("\"emitters\": [ { \"shape\": \"hose\", \"center\": [0.2, 0.2, 0.2] } ]", "'emitters[0].shape' = 'hose': must be \"nozzle\" or \"box\"")]
        [TestCase("\"emitters\": [ { \"shape\": \"nozzle\", \"center\": [0.2, 0.2, 0.2], \"radius\": 0.02, \"speed\": 1 } ]", "'emitters[0].direction' is required")]
        [TestCase("\"emitters\": [ { \"shape\": \"nozzle\", \"center\": [0.2, 0.3, 0.2], \"direction\": [0, -1, 0], \"radius\": 0.02, \"speed\": 1, \"rate\": 900, \"end\": 1 } ]", "Emitters[0].Rate = 900: must be at most 250 particles/s")]
        [TestCase("\"emitters\": [ { \"shape\": \"nozzle\", \"center\": [0.2, 0.3, 0.2], \"direction\": [0, -1, 0], \"radius\": 0.02, \"speed\": 1, \"rate\": 100, \"volumeFlow\": 1e-4 } ]", "both 'rate' and 'volumeFlow'")]
        [TestCase("\"emitters\": [ { \"shape\": \"box\", \"center\": [0.2, 0.3, 0.2], \"size\": [0.04, 0.04, 0.04] } ]", "'emitters[0]' needs 'rate' (particles/s) or 'volumeFlow'")]
        [TestCase("\"emitters\": [ { \"shape\": \"box\", \"center\": [0.2, 0.3, 0.2], \"size\": [0.04, 0.04, 0.04], \"rate\": 10, \"speed\": 2 } ]", "unknown field 'speed' in 'emitters[0]'")]
        [TestCase("\"emitters\": [ { \"shape\": \"box\", \"center\": [0.2, 0.3, 0.2], \"size\": [0.04, 0.04, 0.04], \"rate\": 10, \"start\": -1, \"end\": 2 } ]", "Emitters[0].Start = -1")]
        [TestCase("\"emitters\": [ { \"shape\": \"box\", \"center\": [0.2, 0.3, 0.2], \"size\": [0.04, 0.04, 0.04], \"rate\": 10 } ]", "Capacity = 0")]
        [TestCase("\"capacity\": 100, \"emitters\": [ { \"shape\": \"box\", \"center\": [0.2, 0.3, 0.2], \"size\": [0.04, 0.04, 0.04], \"rate\": 10, \"end\": 1 } ]", "Capacity = 100: must be at least the initial particle count (125)")]
        [TestCase("\"capacity\": -5", "'capacity' must be an integer")]
        [TestCase("\"drains\": [ { \"shape\": \"sphere\", \"center\": [0.2, 0.2, 0.2] } ]", "'drains[0].radius' is required")]
        [TestCase("\"drains\": [ { \"shape\": \"sphere\", \"center\": [0.2, 0.2, 0.2], \"radius\": -1 } ]", "Drains[0].Radius = -1")]
        [TestCase("\"drains\": [ { \"shape\": \"box\", \"center\": [0.2, 0.2, 0.2], \"size\": [0.1, 0.1, 0.1], \"radius\": 1 } ]", "unknown field 'radius' in 'drains[0]'")]
        public void AnInvalidEmitterOrDrainExitsWithTwoAndNamesTheProblem(string field, string message)
        {
            var (code, _, stderr) = Rill("run", SceneFile(Valid.Replace("\"settings\"", field + ",\n  \"settings\"")), "--out", dir);
            Assert.That(code, Is.EqualTo(2));
            Assert.That(stderr, Does.Contain(message));
        }

        [Test]
        public void RunReportsTheParticlesThatCameAndWent()
        {
            string scene = SceneFile(Valid.Replace("\"settings\"",
                "\"emitters\": [ { \"shape\": \"nozzle\", \"center\": [0.2, 0.3, 0.2], \"direction\": [0, -1, 0], \"radius\": 0.02, \"speed\": 1, \"end\": 0.02 } ],\n" +
                "  \"drains\": [ { \"shape\": \"box\", \"center\": [0.05, 0.05, 0.05], \"size\": [0.04, 0.04, 0.04] } ],\n  \"settings\""));
            var (code, stdout, stderr) = Rill("run", scene, "--steps", "60", "--out", dir, "--dump");
            Assert.That(code, Is.EqualTo(0), stderr);
            using var report = JsonDocument.Parse(File.ReadAllText(Path.Combine(dir, "report.json")));
            JsonElement flow = report.RootElement.GetProperty("particleFlow");
            // The nozzle's default rate is its most, 5 points every spacing / speed: 250 particles/s for 0.02 s.
            Assert.That(flow.GetProperty("emitted").GetInt32(), Is.EqualTo(5));
            Assert.That(flow.GetProperty("capacity").GetInt32(), Is.EqualTo(130));
            int drained = flow.GetProperty("drained").GetInt32(), live = flow.GetProperty("finalParticles").GetInt32();
            Assert.That(drained, Is.GreaterThanOrEqualTo(8), "at least the 2 x 2 x 2 lattice points in the drain at the start");
            Assert.That(live, Is.EqualTo(125 + 5 - drained));
            Assert.That(stdout, Does.Contain($"particles: 125 at the start + 5 emitted - {drained} drained = {live} of capacity 130"));
            string[] csv = File.ReadAllLines(Path.Combine(dir, "particles.csv"));
            Assert.That(csv.Length, Is.EqualTo(1 + live));
            Assert.That(csv[^1], Does.StartWith("129,"), "the last emitted particle's id");
        }

        [Test]
        public void TheFountainSampleIsAValidScene()
        {
            var sample = global::Rill.Sph.Host.Cli.SceneFile.Load(Path.Combine(PackageRoot.Path, "Samples~/Fountain/fountain.json"));
            Assert.That(sample.Scene.Emitters, Has.Count.EqualTo(1));
            Assert.That(sample.Scene.Drains, Has.Count.EqualTo(1));
            Assert.That(sample.Scene.ResolvedCapacity(), Is.EqualTo(2400 + 2000));
        }

        [Test]
        public void TheDamBreakSampleIsAValidScene()
        {
            var sample = global::Rill.Sph.Host.Cli.SceneFile.Load(Commands.SamplePath("dam-break.json"));
            Assert.That(global::Rill.Sph.Core.ParticleLattice.Count(sample.Scene), Is.EqualTo(16000));
            Assert.That(sample.Duration, Is.EqualTo(5.0));
        }
    }
}
