using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Numerics;
using System.Text.Json;
using Rill.Sph.Core;
using Rill.Sph.Host.Bodies;

namespace Rill.Sph.Host.Cli
{
    /// <summary>A problem in a scene file or a command line: exit code 2.</summary>
    public sealed class UsageException : Exception
    {
        public UsageException(string message) : base(message) { }
    }

    /// <summary>
    /// Reads the scene format of Documentation~/scene-format.md. Strict: unknown or mistyped fields
    /// are errors that name the field, so a typo never silently becomes a default.
    /// </summary>
    public static class SceneFile
    {
        public sealed class Loaded
        {
            public string Name;
            public FluidScene Scene;
            /// <summary>Simulated seconds a plain run covers.</summary>
            public double Duration;
            /// <summary>Where the movie and the pictures are seen from.</summary>
            public CameraBlock Camera;
            /// <summary>The colliders with a density: rigid bodies the fluid moves (RigidBodies).</summary>
            public List<Body> Bodies = new List<Body>();
            /// <summary>What baking each mesh collider's field took, in the order they were baked.</summary>
            public List<string> Bakes = new List<string>();
        }

        /// <summary>A collider of the scene that is a uniform solid the fluid moves.</summary>
        public sealed class Body
        {
            public int Collider;
            public double Density;
            public bool FreezeRotation;
            /// <summary>The solid's mass, inertia and bounds: a mesh's from its triangles, about its centre of mass.</summary>
            public RigidBodyMass Mass;
        }

        /// <summary>The largest scene file read.</summary>
        public const long MaxBytes = 16L << 20;

        /// <summary>The scene's "camera": a perspective view of the box frame, and the light.</summary>
        public sealed class CameraBlock
        {
            public Vector3 Position, Target;
            public float FieldOfView = 40;
            public int Width = 640, Height = 360;
            public Vector3 LightDirection = new Vector3(0.3f, 1f, -0.5f);
            /// <summary>FluidRenderer's subdivisions of the sphere mesh: 0 gives 20 triangles, each step four times more.</summary>
            public int Subdivisions = 1;

            /// <summary>In front of the box (−z, as a Unity camera looks along +z), a little above, the whole box in view.</summary>
            public static CameraBlock Default(Box container)
            {
                Vector3 centre = (container.Min + container.Max) / 2, size = container.Size;
                float distance = 0.85f * MathF.Max(size.X, 1.8f * size.Y) + size.Z / 2;
                return new CameraBlock
                {
                    Position = centre + new Vector3(0.1f * size.X, 0.45f * distance, -distance),
                    Target = centre - new Vector3(0, 0.05f * size.Y, 0),
                };
            }
        }

        public static Loaded Load(string path)
        {
            byte[] bytes = InputFile.ReadBytes(path, "scene file", MaxBytes);
            try
            {
                new System.Text.UTF8Encoding(false, throwOnInvalidBytes: true).GetCharCount(bytes);
            }
            catch (System.Text.DecoderFallbackException)
            {
                throw new UsageException($"{path}: not UTF-8 text, as JSON must be");
            }
            JsonDocument document;
            try
            {
                document = JsonDocument.Parse(bytes, new JsonDocumentOptions { CommentHandling = JsonCommentHandling.Skip, AllowTrailingCommas = true });
            }
            catch (JsonException e)
            {
                throw new UsageException($"{path}: not valid JSON: {e.Message}");
            }
            using (document)
            {
                RefuseDuplicates(document.RootElement, "", path);
                return Parse(document.RootElement, Path.GetFileNameWithoutExtension(path), path);
            }
        }

        // The parser keeps the last of two equal keys; a scene that says a thing twice is more likely a mistake.
        static void RefuseDuplicates(JsonElement e, string field, string where)
        {
            if (e.ValueKind == JsonValueKind.Array)
            {
                int i = 0;
                foreach (JsonElement item in e.EnumerateArray())
                    RefuseDuplicates(item, $"{field}[{i++}]", where);
            }
            else if (e.ValueKind == JsonValueKind.Object)
            {
                var seen = new HashSet<string>();
                foreach (JsonProperty p in e.EnumerateObject())
                {
                    string name = field.Length == 0 ? p.Name : field + "." + p.Name;
                    if (!seen.Add(p.Name))
                        throw new UsageException($"{where}: '{name}' is given twice: give each field once");
                    RefuseDuplicates(p.Value, name, where);
                }
            }
        }

        public static Loaded Parse(JsonElement root, string defaultName, string where)
        {
            var reader = new Reader(where);
            reader.Object(root, "scene", "name", "duration", "container", "blocks", "particles", "colliders", "jitter", "seed", "settings", "camera",
                "emitters", "drains", "capacity");
            var scene = new FluidScene();
            var loaded = new Loaded { Name = defaultName, Scene = scene, Duration = 1.0 };

            if (root.TryGetProperty("name", out JsonElement name)) loaded.Name = reader.String(name, "name");
            if (root.TryGetProperty("duration", out JsonElement duration)) loaded.Duration = reader.Number(duration, "duration");
            // Every list is counted before its first entry is read: a mesh collider bakes as it is read.
            reader.Count(root, "colliders", FluidCollider.MaxColliders);
            reader.Count(root, "emitters", FluidScene.MaxEmitters);
            reader.Count(root, "drains", FluidScene.MaxDrains);
            reader.Count(root, "particles", FluidScene.MaxParticles);
            if (!root.TryGetProperty("container", out JsonElement container))
                throw new UsageException($"{where}: 'container' is required");
            reader.Object(container, "container", "min", "max");
            scene.Container = reader.Box(container, "container");
            if (root.TryGetProperty("blocks", out JsonElement blocks))
            {
                reader.Array(blocks, "blocks");
                int i = 0;
                foreach (JsonElement block in blocks.EnumerateArray())
                {
                    string field = $"blocks[{i++}]";
                    reader.Object(block, field, "min", "max", "velocity");
                    Box bounds = reader.Box(block, field);
                    Vector3 velocity = block.TryGetProperty("velocity", out JsonElement v) ? reader.Vector(v, field + ".velocity") : Vector3.Zero;
                    scene.Blocks.Add(new FluidBlock(bounds, velocity));
                }
            }
            if (root.TryGetProperty("particles", out JsonElement particles))
            {
                reader.Array(particles, "particles");
                int i = 0;
                foreach (JsonElement particle in particles.EnumerateArray())
                {
                    string field = $"particles[{i++}]";
                    reader.Object(particle, field, "position", "velocity");
                    if (!particle.TryGetProperty("position", out JsonElement p))
                        throw new UsageException($"{where}: '{field}.position' is required");
                    Vector3 velocity = particle.TryGetProperty("velocity", out JsonElement v) ? reader.Vector(v, field + ".velocity") : Vector3.Zero;
                    scene.Particles.Add(new FluidParticle(reader.Vector(p, field + ".position"), velocity));
                }
            }
            if (root.TryGetProperty("jitter", out JsonElement jitter)) scene.Jitter = reader.Single(jitter, "jitter");
            if (root.TryGetProperty("seed", out JsonElement seed)) scene.Seed = reader.UInt(seed, "seed");
            if (root.TryGetProperty("settings", out JsonElement settings)) ReadSettings(reader, settings, scene.Settings);
            ReadEmittersAndDrains(reader, root, scene);
            // After the settings: a mesh's field is baked at a share of the spacing, with a margin of the kernel radius.
            if (root.TryGetProperty("colliders", out JsonElement colliders))
            {
                reader.Array(colliders, "colliders");
                var meshes = new MeshCache { Bakes = loaded.Bakes };
                int i = 0;
                foreach (JsonElement collider in colliders.EnumerateArray())
                {
                    string field = $"colliders[{i}]";
                    if (collider.ValueKind != JsonValueKind.Object)
                        throw new UsageException($"{reader.Where}: '{field}' must be an object, not {collider.ValueKind}");
                    double? density = null;
                    if (collider.TryGetProperty("density", out JsonElement densityValue))
                    {
                        double rho = reader.Number(densityValue, field + ".density");
                        if (!(rho > 0))
                            throw new UsageException($"{reader.Where}: '{field}.density' = {rho}: must be a density > 0 kg/m^3");
                        density = rho;
                    }
                    scene.Colliders.Add(ReadCollider(reader, collider, field, where, scene.Settings, scene.Container, density, meshes, out RigidBodyMass meshMass));
                    if (density != null)
                    {
                        bool freeze = collider.TryGetProperty("freezeRotation", out JsonElement f) && reader.Bool(f, field + ".freezeRotation");
                        loaded.Bodies.Add(new Body { Collider = i, Density = density.Value, FreezeRotation = freeze, Mass = meshMass });
                        scene.Colliders[i] = scene.Colliders[i].Reporting();
                    }
                    else if (collider.TryGetProperty("freezeRotation", out _))
                        throw new UsageException($"{reader.Where}: '{field}.freezeRotation' needs a 'density': only a body the fluid moves turns");
                    i++;
                }
            }
            loaded.Camera = CameraBlock.Default(scene.Container);
            if (root.TryGetProperty("camera", out JsonElement camera)) ReadCamera(reader, camera, loaded.Camera);

            if (double.IsNaN(loaded.Duration) || double.IsInfinity(loaded.Duration) || loaded.Duration <= 0)
                throw new UsageException($"{where}: duration = {loaded.Duration}: must be a finite number of seconds > 0");
            float step = scene.Settings.TimeStep;
            if (step > 0 && loaded.Duration / step > Commands.MaxSteps)
                throw new UsageException($"{where}: duration = {loaded.Duration} s: at most {Commands.MaxSteps} steps of settings.timeStep ({step} s), {Commands.MaxSteps * (double)step:G4} s");
            var problems = scene.Validate();
            if (problems.Count > 0)
                throw new UsageException($"{where}: invalid scene:\n  " + string.Join("\n  ", problems));
            // An analytic body's mass comes from its extents, once they are known valid; a mesh body's was checked before its bake.
            foreach (Body body in loaded.Bodies)
            {
                FluidCollider c = scene.Colliders[body.Collider];
                if (c.Shape == ColliderShape.Mesh) continue;
                body.Mass = RigidBodyMass.OfShape(c, body.Density);
                CheckBody(reader, $"colliders[{body.Collider}]", c, body.Mass, scene.Container);
            }
            return loaded;
        }

        // Every body starts inside the container, which it must fit.
        static void CheckBody(Reader reader, string field, FluidCollider c, RigidBodyMass mass, Box container)
        {
            // An invalid container is named by the scene's validation instead.
            if (!(container.Min.X < container.Max.X && container.Min.Y < container.Max.Y && container.Min.Z < container.Max.Z)) return;
            Box bounds = RigidBody.Solid(c, mass).WorldBounds();
            Vector3 size = bounds.Size, room = container.Size;
            if (size.X > room.X || size.Y > room.Y || size.Z > room.Z)
                throw new UsageException($"{reader.Where}: '{field}' is a body of {size.X:G4} x {size.Y:G4} x {size.Z:G4} m as it is turned: it must fit the container, " +
                                         $"{room.X:G4} x {room.Y:G4} x {room.Z:G4} m");
            if (!container.Contains(bounds))
                throw new UsageException($"{reader.Where}: '{field}' is a body that starts reaching out of the container: its bounds {bounds} must be inside {container}");
        }

        // Shapes by name; rotation as Euler angles in degrees, applied z, x, y as Unity's Transform applies them.
        static FluidCollider ReadCollider(Reader reader, JsonElement e, string field, string scenePath, FluidSettings settings, Box container, double? density,
            MeshCache meshes, out RigidBodyMass meshMass)
        {
            meshMass = default;
            reader.Object(e, field, "shape", "center", "radius", "halfSize", "halfLength", "rotation", "velocity", "angularVelocity", "density", "freezeRotation",
                "mesh", "scale", "cell");
            string Require(string name) => e.TryGetProperty(name, out _) ? name : throw new UsageException($"{reader.Where}: '{field}.{name}' is required");
            Vector3 center = reader.Vector(e.GetProperty(Require("center")), field + ".center");
            Quaternion rotation = Quaternion.Identity;
            if (e.TryGetProperty("rotation", out JsonElement r))
            {
                Vector3 degrees = reader.Vector(r, field + ".rotation") * (MathF.PI / 180);
                rotation = Quaternion.CreateFromYawPitchRoll(degrees.Y, degrees.X, degrees.Z);
            }
            string shape = reader.String(e.GetProperty(Require("shape")), field + ".shape");
            FluidCollider c;
            switch (shape)
            {
                case "sphere":
                    c = FluidCollider.Sphere(center, reader.Single(e.GetProperty(Require("radius")), field + ".radius"));
                    c.Rotation = rotation;
                    break;
                case "box":
                    c = FluidCollider.Box(center, reader.Vector(e.GetProperty(Require("halfSize")), field + ".halfSize"), rotation);
                    break;
                case "capsule":
                    c = FluidCollider.Capsule(center, reader.Single(e.GetProperty(Require("radius")), field + ".radius"),
                        reader.Single(e.GetProperty(Require("halfLength")), field + ".halfLength"), rotation);
                    break;
                case "mesh":
                {
                    // A body is checked against the container as soon as its solid is known, before its field is baked.
                    Vector3 origin = center;
                    void Check(RigidBodyMass mass, Vector3 centreOfMass)
                        => CheckBody(reader, field, FluidCollider.Mesh(origin + Vector3.Transform(centreOfMass, rotation), rotation, null), mass, container);
                    MeshCache.Baked baked = BakeMesh(reader, e, field, scenePath, settings, density, meshes, Check);
                    // A mesh baked before for another collider was checked there, at that one's place.
                    if (density != null) Check(baked.Mass, baked.Centre);
                    // The field is centred on the mesh's bounds, a body's on its centre of mass; `center` is where the mesh's origin goes.
                    c = FluidCollider.Mesh(center + Vector3.Transform(baked.Centre, rotation), rotation, baked.Field);
                    meshMass = baked.Mass;
                    break;
                }
                default:
                    throw new UsageException($"{reader.Where}: '{field}.shape' = '{shape}': must be \"sphere\", \"box\", \"capsule\" or \"mesh\"");
            }
            foreach (var (name, allowed) in new[] { ("radius", shape == "sphere" || shape == "capsule"), ("halfSize", shape == "box"), ("halfLength", shape == "capsule"),
                ("mesh", shape == "mesh"), ("scale", shape == "mesh"), ("cell", shape == "mesh") })
                if (!allowed && e.TryGetProperty(name, out _))
                    throw new UsageException($"{reader.Where}: '{field}.{name}' is not a field of a {shape}");
            if (e.TryGetProperty("velocity", out JsonElement v)) c.Velocity = reader.Vector(v, field + ".velocity");
            if (e.TryGetProperty("angularVelocity", out JsonElement w)) c.AngularVelocity = reader.Vector(w, field + ".angularVelocity");
            return c;
        }

        // After the settings: a volume flow becomes a rate at the scene's particle spacing.
        static void ReadEmittersAndDrains(Reader reader, JsonElement root, FluidScene scene)
        {
            if (root.TryGetProperty("capacity", out JsonElement capacity))
            {
                uint n = reader.UInt(capacity, "capacity");
                if (n > FluidScene.MaxParticles)
                    throw new UsageException($"{reader.Where}: 'capacity' = {n}: must be at most {FluidScene.MaxParticles}, or 0 for the initial particles plus all the emitters emit");
                scene.Capacity = (int)n;
            }
            if (root.TryGetProperty("emitters", out JsonElement emitters))
            {
                reader.Array(emitters, "emitters");
                int i = 0;
                foreach (JsonElement e in emitters.EnumerateArray())
                    scene.Emitters.Add(ReadEmitter(reader, e, $"emitters[{i++}]", scene.Settings.ParticleSpacing));
            }
            if (root.TryGetProperty("drains", out JsonElement drains))
            {
                reader.Array(drains, "drains");
                int i = 0;
                foreach (JsonElement d in drains.EnumerateArray())
                {
                    string field = $"drains[{i++}]";
                    string shape = Shape(reader, d, field, "box", "sphere");
                    Vector3 center = reader.Vector(Required(reader, d, field, "center"), field + ".center");
                    if (shape == "box")
                    {
                        reader.Object(d, field, "shape", "center", "size");
                        scene.Drains.Add(Drain.Box(center, reader.Vector(Required(reader, d, field, "size"), field + ".size")));
                    }
                    else
                    {
                        reader.Object(d, field, "shape", "center", "radius");
                        scene.Drains.Add(Drain.Sphere(center, reader.Single(Required(reader, d, field, "radius"), field + ".radius")));
                    }
                }
            }
        }

        static Emitter ReadEmitter(Reader reader, JsonElement e, string field, float spacing)
        {
            string shape = Shape(reader, e, field, "nozzle", "box");
            Vector3 center = reader.Vector(Required(reader, e, field, "center"), field + ".center");
            Emitter emitter;
            if (shape == "nozzle")
            {
                reader.Object(e, field, "shape", "center", "direction", "radius", "speed", "rate", "volumeFlow", "start", "end");
                emitter = Emitter.Nozzle(center, reader.Vector(Required(reader, e, field, "direction"), field + ".direction"),
                    reader.Single(Required(reader, e, field, "radius"), field + ".radius"),
                    reader.Single(Required(reader, e, field, "speed"), field + ".speed"), 0);
            }
            else
            {
                reader.Object(e, field, "shape", "center", "size", "velocity", "rate", "volumeFlow", "start", "end");
                Vector3 velocity = e.TryGetProperty("velocity", out JsonElement v) ? reader.Vector(v, field + ".velocity") : Vector3.Zero;
                emitter = Emitter.Box(center, reader.Vector(Required(reader, e, field, "size"), field + ".size"), velocity, 0);
            }

            bool hasRate = e.TryGetProperty("rate", out JsonElement rate), hasFlow = e.TryGetProperty("volumeFlow", out JsonElement flow);
            if (hasRate && hasFlow)
                throw new UsageException($"{reader.Where}: '{field}' has both 'rate' and 'volumeFlow': give one");
            if (hasRate)
                emitter.Rate = reader.Single(rate, field + ".rate");
            else if (hasFlow)
                emitter.Rate = Emitter.RateOfVolumeFlow(reader.Single(flow, field + ".volumeFlow"), spacing);
            else if (shape == "nozzle" && emitter.Speed > 0 && emitter.Radius >= 0)
                emitter.Rate = (float)Emitter.MaxNozzleRate(emitter.PointCount(spacing), emitter.Speed, spacing);
            else
                throw new UsageException($"{reader.Where}: '{field}' needs 'rate' (particles/s) or 'volumeFlow' (m^3/s)");

            if (e.TryGetProperty("start", out JsonElement start)) emitter.Start = reader.Single(start, field + ".start");
            if (e.TryGetProperty("end", out JsonElement end)) emitter.End = reader.Single(end, field + ".end");
            return emitter;
        }

        static string Shape(Reader reader, JsonElement e, string field, params string[] shapes)
        {
            if (e.ValueKind != JsonValueKind.Object)
                throw new UsageException($"{reader.Where}: '{field}' must be an object, not {e.ValueKind}");
            string shape = reader.String(Required(reader, e, field, "shape"), field + ".shape");
            if (System.Array.IndexOf(shapes, shape) < 0)
                throw new UsageException($"{reader.Where}: '{field}.shape' = '{shape}': must be \"{string.Join("\" or \"", shapes)}\"");
            return shape;
        }

        static JsonElement Required(Reader reader, JsonElement e, string field, string name)
        {
            if (!e.TryGetProperty(name, out JsonElement value))
                throw new UsageException($"{reader.Where}: '{field}.{name}' is required");
            return value;
        }

        // A Wavefront OBJ file beside the scene, its vertices times scale about the origin; the field's nodes `cell` apart
        // (half the spacing unless given, at most the kernel radius), reaching the kernel radius and two nodes beyond the
        // mesh, centred on the mesh's bounds, or for a body on its centre of mass, which (in the mesh's frame) is Baked.Centre.
        static MeshCache.Baked BakeMesh(Reader reader, JsonElement e, string field, string scenePath, FluidSettings settings, double? density, MeshCache meshes,
            Action<RigidBodyMass, Vector3> checkBody)
        {
            if (!e.TryGetProperty("mesh", out JsonElement m))
                throw new UsageException($"{reader.Where}: '{field}.mesh' is required: an OBJ file, relative to the scene file");
            string path = Path.Combine(Path.GetDirectoryName(Path.GetFullPath(scenePath)) ?? ".", reader.String(m, field + ".mesh"));
            float scale = e.TryGetProperty("scale", out JsonElement sc) ? reader.Single(sc, field + ".scale") : 1f;
            if (!(scale > 0))
                throw new UsageException($"{reader.Where}: '{field}.scale' = {scale}: must be a number > 0");
            float h = settings.SmoothingRadius;
            float cell = e.TryGetProperty("cell", out JsonElement ce) ? reader.Single(ce, field + ".cell") : 0.5f * settings.ParticleSpacing;
            if (!(cell > 0))
                throw new UsageException($"{reader.Where}: '{field}.cell' = {cell}: must be a node spacing > 0 m");
            if (h > 0 && cell > h)
                throw new UsageException($"{reader.Where}: '{field}.cell' = {cell}: must be at most settings.smoothingRadius ({h} m): a coarser field cannot show the fluid the mesh's shape");
            return meshes.Get((path, scale, cell, density), () =>
            {
                var (vertices, triangles) = ObjFile.Read(path, field + ".mesh");
                for (int i = 0; i < vertices.Count; i++)
                {
                    vertices[i] *= scale;
                    if (!float.IsFinite(vertices[i].X) || !float.IsFinite(vertices[i].Y) || !float.IsFinite(vertices[i].Z))
                        throw new UsageException($"{reader.Where}: '{field}.scale' = {scale}: vertex {i + 1} of {path} times the scale is not a finite point");
                }
                try
                {
                    var baked = new MeshCache.Baked();
                    Vector3? centreOn = null;
                    if (density != null)
                    {
                        baked.Mass = RigidBodyMass.OfMesh(vertices, triangles, density.Value, out Vector3 centreOfMass);
                        centreOn = centreOfMass;
                        checkBody(baked.Mass, centreOfMass);
                    }
                    // The node count, checked in closed form before anything is baked, against this field and all the scene's.
                    float margin = h + 2 * cell;
                    SignedDistanceField.CheckNodes(HalfExtent(vertices, triangles, centreOn, margin), cell);
                    long nodes = (long)SignedDistanceField.CountNodes(HalfExtent(vertices, triangles, centreOn, margin), cell).total;
                    if (meshes.Nodes + nodes > FluidScene.MaxFieldNodes)
                        throw new ArgumentException($"with this field's {nodes} nodes the scene's mesh fields hold {meshes.Nodes + nodes}: at most {FluidScene.MaxFieldNodes} (FluidScene.MaxFieldNodes)");
                    meshes.Nodes += nodes;
                    var progress = new BakeProgress(field, triangles.Count / 3);
                    var clock = System.Diagnostics.Stopwatch.StartNew();
                    TimeSpan cpu = System.Diagnostics.Process.GetCurrentProcess().TotalProcessorTime;
                    baked.Field = SignedDistanceField.FromMesh(vertices, triangles, margin, cell, out baked.Centre, centreOn, progress.Report);
                    meshes.Bakes.Add($"{field}: {triangles.Count / 3} triangles, {baked.Field.SizeX} x {baked.Field.SizeY} x {baked.Field.SizeZ} = {baked.Field.NodeCount} nodes " +
                                     $"at {cell} m, baked in {clock.Elapsed.TotalSeconds:0.00} s ({(System.Diagnostics.Process.GetCurrentProcess().TotalProcessorTime - cpu).TotalSeconds:0.00} s CPU)");
                    return baked;
                }
                catch (ArgumentException x)
                {
                    throw new UsageException($"{reader.Where}: '{field}.mesh' {path}: {x.Message}");
                }
            });
        }

        static Vector3 HalfExtent(List<Vector3> vertices, List<int> triangles, Vector3? centreOn, float margin)
        {
            Vector3 lo = new Vector3(float.MaxValue), hi = new Vector3(float.MinValue);
            foreach (int i in triangles)
            {
                lo = Vector3.Min(lo, vertices[i]);
                hi = Vector3.Max(hi, vertices[i]);
            }
            Vector3 c = centreOn ?? 0.5f * (lo + hi);
            return Vector3.Max(hi - c, c - lo) + new Vector3(margin);
        }

        /// <summary>The meshes a scene's colliders baked, by file, scale, cell and body density: a mesh used twice is baked once.</summary>
        sealed class MeshCache
        {
            public sealed class Baked
            {
                public SignedDistanceField Field;
                public Vector3 Centre;
                public RigidBodyMass Mass;
            }

            readonly Dictionary<(string, float, float, double?), Baked> baked = new Dictionary<(string, float, float, double?), Baked>();

            /// <summary>Nodes of the distinct fields so far.</summary>
            public long Nodes;
            public List<string> Bakes;

            public Baked Get((string, float, float, double?) key, Func<Baked> bake)
            {
                if (!baked.TryGetValue(key, out Baked b))
                    baked[key] = b = bake();
                return b;
            }
        }

        /// <summary>A progress line on stderr for a bake that takes more than a second; the baking threads report to it.</summary>
        sealed class BakeProgress
        {
            readonly string field;
            readonly int triangles;
            readonly System.Diagnostics.Stopwatch clock = System.Diagnostics.Stopwatch.StartNew();
            Progress line;

            public BakeProgress(string field, int triangles)
            {
                this.field = field;
                this.triangles = triangles;
            }

            public void Report(long done, long total)
            {
                lock (clock)
                {
                    if (line == null && clock.Elapsed.TotalSeconds < 1) return;
                    line ??= new Progress($"baking {field}.mesh ({triangles} triangles), node", total);
                    line.Report(done, $"{clock.Elapsed.TotalSeconds:0} s");
                }
            }
        }

        static void ReadCamera(Reader reader, JsonElement e, CameraBlock c)
        {
            reader.Object(e, "camera", "position", "target", "fieldOfView", "resolution", "light", "subdivisions");
            if (e.TryGetProperty("subdivisions", out JsonElement subdivisions))
            {
                uint n = reader.UInt(subdivisions, "camera.subdivisions");
                if (n > 3) throw new UsageException($"{reader.Where}: 'camera.subdivisions' = {n}: must be in 0..3");
                c.Subdivisions = (int)n;
            }
            if (e.TryGetProperty("position", out JsonElement position)) c.Position = reader.Vector(position, "camera.position");
            if (e.TryGetProperty("target", out JsonElement target)) c.Target = reader.Vector(target, "camera.target");
            if (e.TryGetProperty("light", out JsonElement light)) c.LightDirection = reader.Vector(light, "camera.light");
            if (e.TryGetProperty("fieldOfView", out JsonElement fov))
            {
                c.FieldOfView = reader.Single(fov, "camera.fieldOfView");
                if (!(c.FieldOfView >= 1 && c.FieldOfView <= 170))
                    throw new UsageException($"{reader.Where}: 'camera.fieldOfView' = {c.FieldOfView}: must be in [1, 170] degrees");
            }
            if (e.TryGetProperty("resolution", out JsonElement resolution))
            {
                if (resolution.ValueKind != JsonValueKind.Array || resolution.GetArrayLength() != 2)
                    throw new UsageException($"{reader.Where}: 'camera.resolution' must be an array of 2 integers [width, height]");
                c.Width = (int)reader.UInt(resolution[0], "camera.resolution[0]");
                c.Height = (int)reader.UInt(resolution[1], "camera.resolution[1]");
                if (c.Width < 16 || c.Width > 3840 || c.Height < 16 || c.Height > 2160)
                    throw new UsageException($"{reader.Where}: 'camera.resolution' = [{c.Width}, {c.Height}]: each must be in 16..3840 (width) and 16..2160 (height)");
            }
            if ((c.Target - c.Position).Length() < 1e-6f)
                throw new UsageException($"{reader.Where}: 'camera.position' and 'camera.target' are the same point");
            if (c.LightDirection.Length() < 1e-6f)
                throw new UsageException($"{reader.Where}: 'camera.light' = [0, 0, 0]: must be a direction towards the light, not zero");
        }

        // Every key, type and range of "settings" comes from the settings tables (FluidSettings.Table and its method blocks).
        static void ReadSettings(Reader reader, JsonElement e, FluidSettings s) => ReadBlock(reader, e, "settings", FluidSettings.Table, s);

        static void ReadBlock(Reader reader, JsonElement e, string where, SettingsTable table, object block)
        {
            reader.Object(e, where, table.Rows.Select(r => r.Key).ToArray());
            foreach (JsonProperty p in e.EnumerateObject())
            {
                string field = where + "." + p.Name;
                switch (table.Find(p.Name))
                {
                    case NumberSetting n: n.Value(block) = reader.Single(p.Value, field); break;
                    case IntegerSetting i: i.Value(block) = (int)Math.Min(reader.UInt(p.Value, field), int.MaxValue); break;
                    case FlagSetting f: f.Value(block) = reader.Bool(p.Value, field); break;
                    case VectorSetting v: v.Value(block) = reader.Vector(p.Value, field); break;
                    case ChoiceSetting c:
                        string name = reader.String(p.Value, field);
                        int? value = c.Parse(name);
                        if (value == null || name != name.ToLowerInvariant())
                            throw new UsageException($"{reader.Where}: '{field}' = '{name}': must be {ChoiceSetting.OneOf(c.Names.Select(x => $"\"{x.ToLowerInvariant()}\"").ToList())}");
                        c.Set(block, value.Value);
                        break;
                    case BlockSetting b: ReadBlock(reader, p.Value, field, b.Table, b.Get(block)); break;
                    case Setting other: throw new NotSupportedException($"{field}: the scene reader has no case for {other.GetType().Name}");
                }
            }
        }

        sealed class Reader
        {
            readonly string where;

            public Reader(string where) => this.where = where;

            public string Where => where;

            public void Object(JsonElement e, string field, params string[] allowed)
            {
                if (e.ValueKind != JsonValueKind.Object)
                    throw new UsageException($"{where}: '{field}' must be an object, not {e.ValueKind}");
                var known = new HashSet<string>(allowed);
                foreach (JsonProperty p in e.EnumerateObject())
                    if (!known.Contains(p.Name))
                        throw new UsageException($"{where}: unknown field '{p.Name}' in '{field}' (allowed: {string.Join(", ", allowed)})");
            }

            public void Array(JsonElement e, string field)
            {
                if (e.ValueKind != JsonValueKind.Array)
                    throw new UsageException($"{where}: '{field}' must be an array, not {e.ValueKind}");
            }

            /// <summary>A finite number: JSON's 1e400 reads as infinity, which no field accepts.</summary>
            public double Number(JsonElement e, string field)
            {
                if (e.ValueKind != JsonValueKind.Number)
                    throw new UsageException($"{where}: '{field}' must be a number, not {e.ValueKind}");
                double x = e.GetDouble();
                if (!double.IsFinite(x))
                    throw new UsageException($"{where}: '{field}' = {e.GetRawText()}: must be a finite number");
                return x;
            }

            /// <summary>A number that a float holds: within +-3.4e38, else it would become infinity.</summary>
            public float Single(JsonElement e, string field)
            {
                double x = Number(e, field);
                if (Math.Abs(x) > float.MaxValue)
                    throw new UsageException($"{where}: '{field}' = {e.GetRawText()}: must be within +-{float.MaxValue:G3}");
                return (float)x;
            }

            /// <summary>Refuses a list of more than max entries before any is read.</summary>
            public void Count(JsonElement root, string field, int max)
            {
                if (root.ValueKind == JsonValueKind.Object && root.TryGetProperty(field, out JsonElement list) && list.ValueKind == JsonValueKind.Array && list.GetArrayLength() > max)
                    throw new UsageException($"{where}: '{field}' has {list.GetArrayLength()} entries: at most {max}");
            }

            public bool Bool(JsonElement e, string field)
            {
                if (e.ValueKind != JsonValueKind.True && e.ValueKind != JsonValueKind.False)
                    throw new UsageException($"{where}: '{field}' must be true or false, not {e.ValueKind}");
                return e.GetBoolean();
            }

            public uint UInt(JsonElement e, string field)
            {
                if (e.ValueKind != JsonValueKind.Number || !e.TryGetUInt32(out uint value))
                    throw new UsageException($"{where}: '{field}' must be an integer in 0..{uint.MaxValue}");
                return value;
            }

            public string String(JsonElement e, string field)
            {
                if (e.ValueKind != JsonValueKind.String)
                    throw new UsageException($"{where}: '{field}' must be a string, not {e.ValueKind}");
                return e.GetString();
            }

            public Vector3 Vector(JsonElement e, string field)
            {
                if (e.ValueKind != JsonValueKind.Array || e.GetArrayLength() != 3)
                    throw new UsageException($"{where}: '{field}' must be an array of 3 numbers");
                return new Vector3(Single(e[0], field + "[0]"), Single(e[1], field + "[1]"), Single(e[2], field + "[2]"));
            }

            public Box Box(JsonElement e, string field)
            {
                if (e.ValueKind != JsonValueKind.Object)
                    throw new UsageException($"{where}: '{field}' must be an object with 'min' and 'max'");
                if (!e.TryGetProperty("min", out JsonElement min) || !e.TryGetProperty("max", out JsonElement max))
                    throw new UsageException($"{where}: '{field}' needs both 'min' and 'max'");
                return new Box(Vector(min, field + ".min"), Vector(max, field + ".max"));
            }
        }
    }
}
