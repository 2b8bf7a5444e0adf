using System;
using System.Collections.Generic;
using System.Linq;
using System.Numerics;
using Rill.Sph.Core;
using Rill.Sph.Host.Bodies;

namespace Rill.Sph.Host.Validation
{
    /// <summary>
    /// Issue 9's leak cases: fluid driven hard at colliders, judged by the particles of the fluid body the safety
    /// clamp found inside a collider (which the clamp's own output, always outside, cannot show) and by the
    /// particles found inside at each sampled step before any could be moved out by a later substep.
    /// </summary>
    public static class ColliderCases
    {
        public sealed class Outcome
        {
            public string Case;
            public int Particles;
            public long Steps;
            public long ColliderPenetrations, ColliderSprayContacts, WallPenetrations;
            public int MostInsideAtASample;
            public double WallSeconds;
            public FluidDiagnostics Final;
        }

        static FluidScene Water(Box container, float spacing)
        {
            var scene = new FluidScene { Container = container, Settings = FluidSettings.Water(spacing) };
            scene.Settings.CourantNumber = 0.1f;
            return scene;
        }

        /// <summary>(name, scene, seconds to run).</summary>
        public static IEnumerable<(string name, FluidScene scene, double duration)> All(CaseSize size)
        {
            float s = size == CaseSize.Full ? 0.005f : 0.01f;

            // A column of water shot at 10 m/s at a plate one spacing thick, turned 30 degrees about z and 20 about y.
            FluidScene jet = Water(new Box(Vector3.Zero, new Vector3(0.5f, 0.3f, 0.2f)), s);
            jet.Settings.Gravity = Vector3.Zero;
            jet.Blocks.Add(new FluidBlock(new Box(new Vector3(0.02f, 0.13f, 0.08f), new Vector3(0.18f, 0.17f, 0.12f)), new Vector3(10, 0, 0)));
            jet.Colliders.Add(FluidCollider.Box(new Vector3(0.35f, 0.15f, 0.1f), new Vector3(0.5f * s, 0.1f, 0.08f),
                Quaternion.CreateFromYawPitchRoll(20 * MathF.PI / 180, 0, 30 * MathF.PI / 180)));
            yield return ("jet at 10 m/s into a thin turned plate", jet, 0.05);

            // A paddle swept at 2 m/s through a pool, and one turning at 20 rad/s in it.
            FluidScene paddle = Water(new Box(Vector3.Zero, new Vector3(0.4f, 0.16f, 0.08f)), s);
            paddle.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.4f, 0.06f, 0.08f))));
            paddle.Colliders.Add(FluidCollider.Box(new Vector3(0.05f, 0.08f, 0.04f), new Vector3(0.01f, 0.07f, 0.025f)).Moving(new Vector3(2, 0, 0)));
            paddle.Colliders.Add(FluidCollider.Capsule(new Vector3(0.32f, 0.04f, 0.04f), 0.01f, 0.03f, Quaternion.CreateFromYawPitchRoll(0, 0, MathF.PI / 2))
                .Moving(Vector3.Zero, new Vector3(0, 0, 20)));
            yield return ("paddles at 2 m/s and 20 rad/s in a pool", paddle, 0.12);

            // Water falling onto a ball on the floor.
            FluidScene ball = Water(new Box(Vector3.Zero, new Vector3(0.2f, 0.3f, 0.2f)), s);
            ball.Blocks.Add(new FluidBlock(new Box(new Vector3(0.03f, 0.12f, 0.03f), new Vector3(0.17f, 0.2f, 0.17f))));
            ball.Colliders.Add(FluidCollider.Sphere(new Vector3(0.1f, 0.05f, 0.1f), 0.05f));
            yield return ("water poured onto a ball", ball, 0.3);

            // Water poured into the bowl of Samples~/Bowl, a mesh collider baked from its OBJ file, until it brims over.
            FluidScene bowl = Water(new Box(Vector3.Zero, new Vector3(0.4f, 0.35f, 0.4f)), s);
            bowl.Blocks.Add(new FluidBlock(new Box(new Vector3(0.14f), new Vector3(0.26f))));
            string package = System.IO.Path.GetDirectoryName(System.IO.Path.GetDirectoryName(Vulkan.ShaderCompiler.FindShaderDirectory()));
            var (vertices, triangles) = Cli.ObjFile.Read(System.IO.Path.Combine(package, "Samples~/Bowl/bowl.obj"), "bowl");
            float cell = 0.5f * s;
            SignedDistanceField field = SignedDistanceField.FromMesh(vertices, triangles, bowl.Settings.SmoothingRadius + 2 * cell, cell, out Vector3 centre);
            bowl.Colliders.Add(FluidCollider.Mesh(new Vector3(0.2f, 0.12f, 0.2f) + centre, Quaternion.Identity, field));
            yield return ("water poured into a mesh bowl to the brim", bowl, 0.6);
        }

        public static Outcome Run(IComputeDevice device, string name, FluidScene scene, double duration)
        {
            using var solver = Runner.Open(device, scene, "colliders: " + name);
            var outcome = new Outcome { Case = name, Particles = solver.ParticleCount };
            ParticleState last = null;
            outcome.WallSeconds = Runner.Run(device, solver, duration, duration / 20, (t, state) =>
            {
                last = state;
                FluidCollider[] colliders = solver.ReadColliders();
                int inside = state.Positions.Count(p => colliders.Any(c => c.SignedDistance(new Double3(p)).Distance < -1e-6));
                outcome.MostInsideAtASample = Math.Max(outcome.MostInsideAtASample, inside);
                return Runner.Healthy(FluidDiagnostics.Measure(state, scene.Settings, scene.Container));
            });
            outcome.Final = FluidDiagnostics.Measure(last, scene.Settings, scene.Container);
            outcome.Steps = solver.StepCount;
            (outcome.ColliderPenetrations, outcome.ColliderSprayContacts) = solver.ColliderCatches;
            outcome.WallPenetrations = outcome.Final.Penetrations - outcome.ColliderPenetrations;
            return outcome;
        }

        /// <summary>
        /// A piston pushing water along a tube without gravity, where nothing else pushes along the tube: the water's
        /// momentum against the impulse the piston's boundary term gave it (ColliderForces.compute), with the clamp's catches,
        /// and the water's mean speed along the tube. The tube is long enough that water thrown at four times the piston's
        /// 0.5 m/s does not reach its far face within the 0.1 s: the faces' mirrors would take momentum the sum does not count.
        /// </summary>
        public static (double momentum, double impulse, long catches, int particles, double meanSpeed) Piston(IComputeDevice device, CaseSize size)
        {
            float s = size == CaseSize.Full ? 0.005f : 0.01f;
            FluidScene scene = Water(new Box(Vector3.Zero, new Vector3(PistonTube, 0.06f, 0.06f)), s);
            scene.Settings.Gravity = Vector3.Zero;
            scene.Blocks.Add(new FluidBlock(new Box(new Vector3(0.06f, 0, 0), new Vector3(0.26f, 0.06f, 0.06f))));
            scene.Colliders.Add(FluidCollider.Box(new Vector3(0.045f, 0.03f, 0.03f), new Vector3(0.01f, 0.05f, 0.05f)).Moving(new Vector3((float)PistonSpeed, 0, 0)).Reporting());
            using var solver = Runner.Open(device, scene);
            var impulses = new Vector3[1];
            var angular = new Vector3[1];
            double impulse = 0;
            while (solver.SimulatedTime < 0.1)
            {
                solver.Step(5);
                solver.ReadColliderImpulses(impulses, angular);
                impulse += impulses[0].X;
            }
            ParticleState state = solver.ReadState();
            double momentum = state.Velocities.Sum(v => (double)v.X) * scene.Settings.ParticleMass;
            var (penetrations, spray) = solver.ClampCatches;
            return (momentum, impulse, penetrations + spray, solver.ParticleCount, state.Velocities.Average(v => (double)v.X));
        }

        /// <summary>The piston's tube (m): its water starts 0.14 m from the far face and the piston moves 0.05 m.</summary>
        public const float PistonTube = 0.6f;

        /// <summary>The piston's speed (m/s); incompressible water ahead of it moves with it.</summary>
        public const double PistonSpeed = 0.5;

        /// <summary>
        /// Float's gaps between the box and the side walls (m): one spacing, where the walls' mirrors hold a single layer
        /// of water against the box and no image of the box (methods.md, Open problems), and five, where the box floats
        /// in open water.
        /// </summary>
        public const float NarrowGap = 0.01f, OpenGap = 0.05f;

        public sealed class Floating
        {
            public double BodyDensity, Draught, ArchimedesDraught, BottomAboveFloor, FinalSpeed, WallSeconds;
            public int Particles;
            public long Steps;

            public double DraughtError => Draught / ArchimedesDraught - 1;
        }

        /// <summary>
        /// A box 6 cm deep of the given density (kg/m^3) let go at its Archimedes draught in a tank of water that leaves
        /// sideGap (m) between the box and each side wall, its rotation frozen (a box this tall is not stable upright);
        /// after duration, the mean draught over the last third (water level far from the box minus the box's bottom)
        /// against Archimedes' (rho_b / rho0) times its height.
        /// </summary>
        public static Floating Float(IComputeDevice device, double density, double duration, float spacing = 0.01f, float sideGap = NarrowGap)
        {
            const float depth = 0.15f, halfHeight = 0.05f, halfDepth = 0.03f;
            float tankDepth = 2 * (halfDepth + sideGap);
            FluidScene scene = Water(new Box(Vector3.Zero, new Vector3(0.4f, 0.3f, tankDepth)), spacing);
            scene.Blocks.Add(new FluidBlock(new Box(Vector3.Zero, new Vector3(0.4f, depth, tankDepth))));
            double archimedes = Math.Min(density / scene.Settings.RestDensity, 1) * 2 * halfHeight;
            var box = FluidCollider.Box(new Vector3(0.2f, depth - (float)archimedes + halfHeight, tankDepth / 2), new Vector3(0.06f, halfHeight, halfDepth));
            scene.Colliders.Add(box);
            using var solver = Runner.Open(device, scene);
            var body = RigidBody.Solid(box, density);
            body.FreezeRotation = true;
            var bodies = new RigidBodies(solver, body);
            var result = new Floating { BodyDensity = density, ArchimedesDraught = archimedes, Particles = solver.ParticleCount };
            var clock = System.Diagnostics.Stopwatch.StartNew();
            var draughts = new List<double>();
            while (solver.SimulatedTime < duration)
            {
                bodies.Step(10);
                if (solver.SimulatedTime < 2 * duration / 3) continue;
                ParticleState state = solver.ReadState();
                draughts.Add(WaterLevel(state, body.Collider, spacing) - (body.Collider.Center.Y - halfHeight));
            }
            result.WallSeconds = clock.Elapsed.TotalSeconds;
            result.Steps = solver.StepCount;
            result.Draught = draughts.Average();
            result.BottomAboveFloor = body.Collider.Center.Y - halfHeight - scene.Container.Min.Y;
            result.FinalSpeed = body.Collider.Velocity.Length();
            return result;
        }

        // The free surface far from the body: the highest particle of each column of one spacing square, half a
        // spacing up (where a lattice's top layer puts it), averaged over the columns.
        static double WaterLevel(ParticleState state, FluidCollider body, float spacing)
        {
            var tops = new Dictionary<(int, int), float>();
            for (int i = 0; i < state.Count; i++)
            {
                Vector4 p = state.Positions[i];
                if (Math.Abs(p.X - body.Center.X) < body.Extents.X + 0.04f) continue;
                var column = ((int)MathF.Floor(p.X / spacing), (int)MathF.Floor(p.Z / spacing));
                tops[column] = tops.TryGetValue(column, out float top) ? Math.Max(top, p.Y) : p.Y;
            }
            return tops.Values.Average() + 0.5 * spacing;
        }

        public static IEnumerable<CaseResult> Rows(IComputeDevice device, CaseSize size)
        {
            foreach (var (name, scene, duration) in All(size))
            {
                Outcome o = Run(device, name, scene, duration);
                yield return new CaseResult("colliders: " + name,
                    $"{o.ColliderPenetrations} pen. in colliders ({o.ColliderSprayContacts} spray), {o.MostInsideAtASample} inside at a sample, {o.Particles} p.",
                    "0 pen. in colliders, none inside", o.ColliderPenetrations == 0 && o.MostInsideAtASample == 0 && Runner.Healthy(o.Final))
                {
                    Kind = CaseKind.Target,
                    Data =
                    {
                        ["particles"] = o.Particles, ["steps"] = o.Steps, ["colliderPenetrations"] = o.ColliderPenetrations,
                        ["colliderSprayContacts"] = o.ColliderSprayContacts, ["wallPenetrations"] = o.WallPenetrations,
                        ["mostInsideAtASample"] = o.MostInsideAtASample, ["wallSeconds"] = o.WallSeconds,
                    },
                };
            }

            var piston = Piston(device, size);
            double mismatch = Math.Abs(piston.momentum + piston.impulse) / Math.Abs(piston.momentum);
            yield return new CaseResult("moving wall: piston's impulse against the water's momentum",
                $"momentum {piston.momentum:0.00000} kg m/s, impulse {-piston.impulse:0.00000} N s ({100 * mismatch:0.###} %), {piston.catches} clamp catches",
                "within 5 %", mismatch <= 0.05 && piston.catches == 0)
            {
                Data = { ["momentum"] = piston.momentum, ["impulse"] = piston.impulse, ["catches"] = piston.catches, ["particles"] = piston.particles },
            };
            // Incompressible water ahead of a piston moves with it; thrown faster, it has been kicked (methods.md, Open problems).
            double kick = piston.meanSpeed / PistonSpeed;
            yield return new CaseResult("moving wall: the water moves with the piston",
                $"mean speed {piston.meanSpeed:0.###} m/s, x{kick:0.##} the piston's {PistonSpeed} m/s", "x0.9 .. x1.1",
                kick >= 0.9 && kick <= 1.1)
            {
                Kind = CaseKind.Target,
                Data = { ["meanSpeed"] = piston.meanSpeed, ["pistonSpeed"] = PistonSpeed },
            };

            double settle = size == CaseSize.Full ? 1.5 : 0.6;
            foreach (float gap in new[] { OpenGap, NarrowGap })
            {
                Floating light = Float(device, 500, settle, sideGap: gap);
                yield return new CaseResult($"buoyancy: a box of 500 kg/m^3 floats at Archimedes' draught, {100 * gap:0} cm from the side walls",
                    $"draught {1000 * light.Draught:0.#} mm against {1000 * light.ArchimedesDraught:0.#} ({100 * light.DraughtError:+0.#;-0.#} %)", "within 5 %",
                    Math.Abs(light.DraughtError) <= 0.05)
                {
                    Kind = CaseKind.Target,
                    Data = { ["sideGap"] = gap, ["draught"] = light.Draught, ["archimedes"] = light.ArchimedesDraught, ["particles"] = light.Particles, ["steps"] = light.Steps },
                };
            }
            Floating heavy = Float(device, 2000, settle);
            yield return new CaseResult("buoyancy: a box of 2000 kg/m^3 sinks",
                $"bottom {1000 * heavy.BottomAboveFloor:0.#} mm above the floor, speed {heavy.FinalSpeed:0.###} m/s", "on the floor (within 2 spacings)",
                heavy.BottomAboveFloor <= 0.02)
            {
                Kind = CaseKind.Target,
                Data = { ["bottomAboveFloor"] = heavy.BottomAboveFloor, ["finalSpeed"] = heavy.FinalSpeed },
            };
        }
    }
}
