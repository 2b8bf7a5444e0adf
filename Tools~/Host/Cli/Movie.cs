using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Numerics;
using Rill.Sph.Core;
using Rill.Sph.Host.Graphics;
using Rill.Sph.Host.Vulkan;

namespace Rill.Sph.Host.Cli
{
    /// <summary>
    /// Frames of a run drawn by the render shaders at a fixed simulated frame rate, encoded as an animated
    /// WebP by img2webp (Debian: webp), which GitHub shows inline. Also keeps the still where the
    /// splash climbs highest up the far wall.
    /// </summary>
    public sealed class Movie : IDisposable
    {
        public const int FramesPerSecond = 30;

        readonly GraphicsContext context;
        readonly SceneView view;
        readonly RenderMode mode;
        readonly string framesDirectory;
        readonly Box container;
        readonly Progress progress;
        int frames;
        Vector4[] positions;
        float bestSplash = float.NegativeInfinity;
        public int StillFrame { get; private set; } = -1;
        public double StillTime { get; private set; }
        public double RenderSeconds { get; private set; }

        public Movie(VulkanComputeDevice device, SceneFile.Loaded scene, RenderMode mode, string framesDirectory, int plannedFrames)
        {
            context = new GraphicsContext(device);
            view = Open(context, scene);
            this.mode = mode;
            container = scene.Scene.Container;
            this.framesDirectory = framesDirectory;
            if (Directory.Exists(framesDirectory)) Directory.Delete(framesDirectory, recursive: true);
            Directory.CreateDirectory(framesDirectory);
            progress = new Progress("frame", plannedFrames);
        }

        public int Frames => frames;

        /// <summary>Draws the solver's particles as they are now and writes the frame.</summary>
        public void Capture(FluidSolver solver, float spacing)
        {
            var clock = Stopwatch.StartNew();
            Render(solver, spacing).Save(FramePath(frames), fast: true);
            TrackSplash(solver);
            frames++;
            RenderSeconds += clock.Elapsed.TotalSeconds;
            progress.Report(frames, $"t = {solver.SimulatedTime:0.000} s");
        }

        /// <summary>The scene's camera and light over the host backdrop.</summary>
        public static SceneView Open(GraphicsContext context, SceneFile.Loaded scene)
        {
            SceneFile.CameraBlock c = scene.Camera;
            var camera = new HostCamera { Position = c.Position, Target = c.Target, FieldOfView = c.FieldOfView };
            var view = new SceneView(context, camera, scene.Scene.Container, c.Width, c.Height, c.Subdivisions);
            view.SetLight(c.LightDirection);
            return view;
        }

        public PngImage Render(FluidSolver solver, float spacing) => Render(view, mode, solver, spacing);

        public static PngImage Render(SceneView view, RenderMode mode, FluidSolver solver, float spacing)
        {
            view.Record(mode, solver.Positions, solver.Velocities, solver.ParticleCount, spacing);
            return PngImage.FromRgba(view.Width, view.Height, view.Read());
        }

        /// <summary>The moment to show in a still: the water highest in the far quarter of the box.</summary>
        void TrackSplash(FluidSolver solver)
        {
            if (positions == null || positions.Length != solver.ParticleCount) positions = new Vector4[solver.ParticleCount];
            solver.Positions.GetData(positions);
            float farX = container.Min.X + 0.75f * container.Size.X, top = float.NegativeInfinity;
            foreach (Vector4 p in positions)
                if (p.X > farX && p.Y > top) top = p.Y;
            if (StillFrame < 0 || top > bestSplash)
            {
                bestSplash = top;
                StillFrame = frames;
                StillTime = solver.SimulatedTime;
            }
        }

        string FramePath(int i) => Path.Combine(framesDirectory, $"frame{i:D4}.png");

        /// <summary>Encodes the frames as an animated WebP that loops, copies the still and removes the frames.</summary>
        public void Encode(string moviePath, string stillPath)
        {
            if (frames == 0) throw new InvalidOperationException("no frames to encode");
            var args = new List<string> { "-loop", "0", "-lossy", "-q", "70", "-m", "4", "-d", (1000 / FramesPerSecond).ToString() };
            args.AddRange(Enumerable.Range(0, frames).Select(FramePath));
            args.Add("-o");
            args.Add(moviePath);
            ExternalTool.Run("img2webp", args, "webp", moviePath);
            if (StillFrame >= 0) File.Copy(FramePath(StillFrame), stillPath, overwrite: true);
            Directory.Delete(framesDirectory, recursive: true);
        }

        public void Dispose()
        {
            view.Dispose();
            context.Dispose();
        }
    }
}
