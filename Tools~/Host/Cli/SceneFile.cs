using System;
using System.Collections.Generic;
using System.IO;
using System.Numerics;
using System.Text.Json;
using Rill.Sph.Core;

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
        }

        /// <summary>A collider of the scene that is a uniform solid the fluid moves.</summary>
        public sealed class Body
        {
            public int Collider;
            public double Density;
            public bool FreezeRotation;
        }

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
            if (!File.Exists(path))
                throw new UsageException($"scene file '{path}' does not exist");
            JsonDocument document;
            try
            {
                document = JsonDocument.Parse(File.ReadAllText(path), new JsonDocumentOptions { CommentHandling = JsonCommentHandling.Skip, AllowTrailingCommas = true });
            }
            catch (JsonException e)
            {
                throw new UsageException($"{path}: not valid JSON: {e.Message}");
            }
            using (document)
                return Parse(document.RootElement, Path.GetFileNameWithoutExtension(path), path);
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
            if (root.TryGetProperty("jitter", out JsonElement jitter)) scene.Jitter = (float)reader.Number(jitter, "jitter");
            if (root.TryGetProperty("seed", out JsonElement seed)) scene.Seed = reader.UInt(seed, "seed");
            if (root.TryGetProperty("settings", out JsonElement settings)) ReadSettings(reader, settings, scene.Settings);
            ReadEmittersAndDrains(reader, root, scene);
            // After the settings: a mesh's field is baked at a share of the spacing, with a margin of the kernel radius.
            if (root.TryGetProperty("colliders", out JsonElement colliders))
            {
                reader.Array(colliders, "colliders");
                int i = 0;
                foreach (JsonElement collider in colliders.EnumerateArray())
                {
                    string field = $"colliders[{i}]";
                    scene.Colliders.Add(ReadCollider(reader, collider, field, where, scene.Settings));
                    if (collider.TryGetProperty("density", out JsonElement density))
                    {
                        double rho = reader.Number(density, field + ".density");
                        if (!(rho > 0) || double.IsInfinity(rho))
                            throw new UsageException($"{reader.Where}: '{field}.density' = {rho}: must be a density > 0 kg/m^3");
                        bool freeze = collider.TryGetProperty("freezeRotation", out JsonElement f) && reader.Bool(f, field + ".freezeRotation");
                        loaded.Bodies.Add(new Body { Collider = i, Density = rho, FreezeRotation = freeze });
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
            var problems = scene.Validate();
            if (problems.Count > 0)
                throw new UsageException($"{where}: invalid scene:\n  " + string.Join("\n  ", problems));
            return loaded;
        }

        // Shapes by name; rotation as Euler angles in degrees, applied z, x, y as Unity's Transform applies them.
        static FluidCollider ReadCollider(Reader reader, JsonElement e, string field, string scenePath, FluidSettings settings)
        {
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
                    c = FluidCollider.Sphere(center, (float)reader.Number(e.GetProperty(Require("radius")), field + ".radius"));
                    c.Rotation = rotation;
                    break;
                case "box":
                    c = FluidCollider.Box(center, reader.Vector(e.GetProperty(Require("halfSize")), field + ".halfSize"), rotation);
                    break;
                case "capsule":
                    c = FluidCollider.Capsule(center, (float)reader.Number(e.GetProperty(Require("radius")), field + ".radius"),
                        (float)reader.Number(e.GetProperty(Require("halfLength")), field + ".halfLength"), rotation);
                    break;
                case "mesh":
                {
                    SignedDistanceField f = BakeMesh(reader, e, field, scenePath, settings, out Vector3 meshCentre);
                    // The field is centred on the mesh's bounds; `center` is where the mesh's origin goes.
                    c = FluidCollider.Mesh(center + Vector3.Transform(meshCentre, rotation), rotation, f);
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
                        scene.Drains.Add(Drain.Sphere(center, (float)reader.Number(Required(reader, d, field, "radius"), field + ".radius")));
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
                    (float)reader.Number(Required(reader, e, field, "radius"), field + ".radius"),
                    (float)reader.Number(Required(reader, e, field, "speed"), field + ".speed"), 0);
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
                emitter.Rate = (float)reader.Number(rate, field + ".rate");
            else if (hasFlow)
                emitter.Rate = Emitter.RateOfVolumeFlow((float)reader.Number(flow, field + ".volumeFlow"), spacing);
            else if (shape == "nozzle" && emitter.Speed > 0 && emitter.Radius >= 0)
                emitter.Rate = (float)Emitter.MaxNozzleRate(emitter.Points(spacing).Count, emitter.Speed, spacing);
            else
                throw new UsageException($"{reader.Where}: '{field}' needs 'rate' (particles/s) or 'volumeFlow' (m^3/s)");

            if (e.TryGetProperty("start", out JsonElement start)) emitter.Start = (float)reader.Number(start, field + ".start");
            if (e.TryGetProperty("end", out JsonElement end)) emitter.End = (float)reader.Number(end, field + ".end");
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
        // (half the spacing unless given), reaching the kernel radius and two nodes beyond the mesh, centred on the mesh's
        // bounds, whose centre (in the mesh's frame) comes out as meshCentre.
        static SignedDistanceField BakeMesh(Reader reader, JsonElement e, string field, string scenePath, FluidSettings settings, out Vector3 meshCentre)
        {
            if (!e.TryGetProperty("mesh", out JsonElement m))
                throw new UsageException($"{reader.Where}: '{field}.mesh' is required: an OBJ file, relative to the scene file");
            string path = Path.Combine(Path.GetDirectoryName(Path.GetFullPath(scenePath)) ?? ".", reader.String(m, field + ".mesh"));
            float scale = e.TryGetProperty("scale", out JsonElement sc) ? (float)reader.Number(sc, field + ".scale") : 1f;
            if (!(scale > 0) || float.IsInfinity(scale))
                throw new UsageException($"{reader.Where}: '{field}.scale' = {scale}: must be a number > 0");
            float cell = e.TryGetProperty("cell", out JsonElement ce) ? (float)reader.Number(ce, field + ".cell") : 0.5f * settings.ParticleSpacing;
            if (!(cell > 0) || float.IsInfinity(cell))
                throw new UsageException($"{reader.Where}: '{field}.cell' = {cell}: must be a node spacing > 0 m");
            var (vertices, triangles) = ObjFile.Read(path, field + ".mesh");
            for (int i = 0; i < vertices.Count; i++)
                vertices[i] *= scale;
            try
            {
                return SignedDistanceField.FromMesh(vertices, triangles, settings.SmoothingRadius + 2 * cell, cell, out meshCentre);
            }
            catch (ArgumentException x)
            {
                throw new UsageException($"{reader.Where}: '{field}.mesh' {path}: {x.Message}");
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
                c.FieldOfView = (float)reader.Number(fov, "camera.fieldOfView");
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

        static void ReadSettings(Reader reader, JsonElement e, FluidSettings s)
        {
            reader.Object(e, "settings", "method", "particleSpacing", "smoothingRadius", "restDensity", "stiffness", "viscosity", "timeStep", "restitution",
                "gravity", "sort", "adaptiveTimeStep", "courantNumber", "dfsph", "wcsph");
            foreach (JsonProperty p in e.EnumerateObject())
            {
                string field = "settings." + p.Name;
                switch (p.Name)
                {
                    case "particleSpacing": s.ParticleSpacing = (float)reader.Number(p.Value, field); break;
                    case "smoothingRadius": s.SmoothingRadius = (float)reader.Number(p.Value, field); break;
                    case "restDensity": s.RestDensity = (float)reader.Number(p.Value, field); break;
                    case "stiffness": s.Stiffness = (float)reader.Number(p.Value, field); break;
                    case "viscosity": s.Viscosity = (float)reader.Number(p.Value, field); break;
                    case "timeStep": s.TimeStep = (float)reader.Number(p.Value, field); break;
                    case "restitution": s.Restitution = (float)reader.Number(p.Value, field); break;
                    case "gravity": s.Gravity = reader.Vector(p.Value, field); break;
                    case "adaptiveTimeStep": s.AdaptiveTimeStep = reader.Bool(p.Value, field); break;
                    case "courantNumber": s.CourantNumber = (float)reader.Number(p.Value, field); break;
                    case "method":
                        string method = reader.String(p.Value, field);
                        if (method == "dfsph") s.Method = PressureMethod.Dfsph;
                        else if (method == "wcsph") s.Method = PressureMethod.Wcsph;
                        else if (method == "muller2003") s.Method = PressureMethod.Muller2003;
                        else throw new UsageException($"{reader.Where}: '{field}' = '{method}': must be \"dfsph\", \"wcsph\" or \"muller2003\"");
                        break;
                    case "dfsph": ReadDfsph(reader, p.Value, s.Dfsph); break;
                    case "wcsph":
                        reader.Object(p.Value, field, "soundSpeed");
                        if (p.Value.TryGetProperty("soundSpeed", out JsonElement c)) s.Wcsph.SoundSpeed = (float)reader.Number(c, field + ".soundSpeed");
                        break;
                    case "sort":
                        string sort = reader.String(p.Value, field);
                        if (sort == "counting") s.Sort = NeighbourSort.Counting;
                        else if (sort == "bitonic") s.Sort = NeighbourSort.Bitonic;
                        else throw new UsageException($"{reader.Where}: '{field}' = '{sort}': must be \"counting\" or \"bitonic\"");
                        break;
                }
            }
        }

        static void ReadDfsph(Reader reader, JsonElement e, DfsphSettings d)
        {
            reader.Object(e, "settings.dfsph", "maxDensityError", "maxDivergenceError", "minDensityIterations", "minDivergenceIterations",
                "maxIterations", "divergenceSolve", "warmStart");
            foreach (JsonProperty p in e.EnumerateObject())
            {
                string field = "settings.dfsph." + p.Name;
                switch (p.Name)
                {
                    case "maxDensityError": d.MaxDensityError = (float)reader.Number(p.Value, field); break;
                    case "maxDivergenceError": d.MaxDivergenceError = (float)reader.Number(p.Value, field); break;
                    case "minDensityIterations": d.MinDensityIterations = (int)reader.UInt(p.Value, field); break;
                    case "minDivergenceIterations": d.MinDivergenceIterations = (int)reader.UInt(p.Value, field); break;
                    case "maxIterations": d.MaxIterations = (int)Math.Min(reader.UInt(p.Value, field), int.MaxValue); break;
                    case "divergenceSolve": d.DivergenceSolve = reader.Bool(p.Value, field); break;
                    case "warmStart": d.WarmStart = (float)reader.Number(p.Value, field); break;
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

            public double Number(JsonElement e, string field)
            {
                if (e.ValueKind != JsonValueKind.Number)
                    throw new UsageException($"{where}: '{field}' must be a number, not {e.ValueKind}");
                return e.GetDouble();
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
                return new Vector3((float)Number(e[0], field + "[0]"), (float)Number(e[1], field + "[1]"), (float)Number(e[2], field + "[2]"));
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
