using System;
using System.Collections.Generic;
using System.Diagnostics;
using Rill.Sph.Core;
using UnityEngine;
using Debug = UnityEngine.Debug;

namespace Rill.Sph
{
    /// <summary>
    /// Runs an SPH fluid in a box of Size metres centred on this GameObject, turned with it. The scale is
    /// not used: children (emitters, drains, obstacles) then keep their own shapes, where a non-uniform
    /// scale would shear a turning child. Each Update simulates the frame's game time (FluidSolver.Advance:
    /// the fluid's clock lands on the frame's end) and waits for nothing; what the frame did arrives a
    /// frame or two later, and with it the water's push on two-way obstacles and the statistics.
    /// </summary>
    [DisallowMultipleComponent]
    [AddComponentMenu("Rill/Fluid Simulator")]
    public sealed class FluidSimulator : MonoBehaviour
    {
        /// <summary>The .compute assets the GPU solver loads, by asset name.</summary>
        public static readonly string[] ShaderNames = { "CountingSort", "NeighbourGrid", "NeighbourList", "Density", "Forces", "Wcsph", "Dfsph", "Viscosity", "Integrate", "TimeStep", "Emitters", "ColliderForces", "NeighbourStats", "Frame", "Statistics" };

        [Tooltip("Edges of the box the fluid is in (m), along this GameObject's axes; it is centred on the GameObject. Changing it refills the box.")]
        [SerializeField] Vector3 size = new Vector3(1.6f, 1f, 0.4f);

        [Tooltip("The fluid's parameters. Empty uses the defaults (the Water preset).")]
        [SerializeField] FluidSettingsAsset settings;

        [Tooltip("Corner of the block of fluid at the start, as a share of the box: (0, 0, 0) is the box's minimum corner, (1, 1, 1) its maximum.")]
        [SerializeField] Vector3 fluidMin = new Vector3(0f, 0f, 0f);

        [Tooltip("Opposite corner of the block of fluid at the start, as a share of the box.")]
        [SerializeField] Vector3 fluidMax = new Vector3(0.4f, 0.8f, 1f);

        [Tooltip("Random offset of each particle from its lattice site, as a share of the spacing; breaks the lattice's symmetry.")]
        [SerializeField, Range(0f, 0.49f)] float jitter = 0.05f;

        [Tooltip("Seed of the jitter: the same seed gives the same start.")]
        [SerializeField] uint seed = 1;

        [Tooltip("Automatic runs the compute shaders where the platform supports them and the same kernels on the CPU (Burst jobs) elsewhere.")]
        [SerializeField] FluidBackend backend = FluidBackend.Automatic;

        [Tooltip("Emitters and drains: the most particles alive at once. 0 takes the block plus all the child emitters emit; an emitter that never stops needs a number here and a drain.")]
        [SerializeField, Min(0)] int capacity = 0;

        [Tooltip("At most this many substeps a frame records. The fluid's clock lands on each frame's end; a frame that needs more substeps than this (a fast splash, a long frame) gives the rest of its time up, so the fluid runs slower than the game instead of stalling it, and the statistics say by how much.")]
        [SerializeField, Range(1, 128)] int maxSubstepsPerFrame = 32;

        IFluidSolver solver;
        bool built;
        // Refilled every frame without allocating: this simulator's obstacles' colliders, and which obstacle each one is.
        readonly List<FluidCollider> colliders = new List<FluidCollider>();
        readonly List<FluidObstacle> colliderOwners = new List<FluidObstacle>();
        readonly System.Numerics.Vector3[] impulses = new System.Numerics.Vector3[FluidCollider.MaxColliders];
        readonly System.Numerics.Vector3[] angularImpulses = new System.Numerics.Vector3[FluidCollider.MaxColliders];
        int uploadedColliders;
        bool twoWay;
        (Vector3 box, Vector3 min, Vector3 max, float jitter, uint seed, float spacing, FluidBackend backend, int capacity) builtFrom;
        FluidSettingsAsset appliedAsset;
        FluidSettings applied, running;
        Quaternion appliedRotation;
        int statisticsRequests;
        float nextStatisticsTime;
        readonly Stopwatch recordTimer = new Stopwatch();
        double recordMilliseconds;

        /// <summary>Every problem with the current settings and scene; empty when they are valid.</summary>
        public IReadOnlyList<SettingsProblem> Problems { get; private set; } = Array.Empty<SettingsProblem>();

        public bool IsRunning => solver != null;
        public int ParticleCount => solver?.ParticleCount ?? 0;
        /// <summary>The rest spacing of the running particles (m).</summary>
        public float ParticleSpacing => running?.ParticleSpacing ?? DefaultSpacing;
        public string BackendName => solver?.Name ?? "none";
        /// <summary>Simulated time as of the newest report (a frame or two behind the game).</summary>
        public double SimulatedTime => solver?.LatestReport?.Time ?? 0;

        /// <summary>Particle positions (float4, xyz in the box's frame: from 0 to the box size); null when not running or without graphics.</summary>
        public GraphicsBuffer PositionBuffer => solver?.PositionBuffer;
        public GraphicsBuffer VelocityBuffer => solver?.VelocityBuffer;

        /// <summary>From the box's frame (origin at its minimum corner, metres) to world space.</summary>
        public Matrix4x4 BoxToWorld => Matrix4x4.TRS(transform.position, transform.rotation, Vector3.one) * Matrix4x4.Translate(-0.5f * BoxSize);

        /// <summary>Edges of the box (m); a change refills it.</summary>
        public Vector3 BoxSize
        {
            get => size;
            set => size = value;
        }

        /// <summary>The block the fluid starts in, as shares of the box.</summary>
        public Vector3 FluidMin => fluidMin;
        public Vector3 FluidMax => fluidMax;

        /// <summary>
        /// Statistics are sampled twice a second while anyone asks for them (the inspector, the benchmark): a frame's
        /// report brings them, reduced on the GPU to 32 bytes, a frame or two later; nothing waits.
        /// </summary>
        public void RequestStatistics() => statisticsRequests++;
        public void ReleaseStatistics() => statisticsRequests = Math.Max(0, statisticsRequests - 1);
        public bool CollectsStatistics => statisticsRequests > 0;
        public FluidStatistics Statistics { get; private set; }

        public FluidBackend Backend
        {
            get => backend;
            set => backend = value;
        }

        public FluidSettingsAsset Settings
        {
            get => settings;
            set => settings = value;
        }

        void OnEnable() => Rebuild();

        void OnDisable() => Release();

        void Update()
        {
            if (!built || !Describe().Equals(builtFrom))
                Rebuild();
            else if (SettingsChanged || transform.rotation != appliedRotation)
            {
                if (solver == null)
                    Rebuild();
                else
                    ApplySettings();
            }
            if (solver == null)
                return;

            // Every frame: an obstacle's velocity is what it moved over this frame's time.
            if (!FollowObstacles())
                return;
            if (CollectsStatistics && Time.realtimeSinceStartup >= nextStatisticsTime)
            {
                solver.RequestSummary();
                nextStatisticsTime = Time.realtimeSinceStartup + 0.5f;
            }
            solver.MaxSubstepsPerFrame = maxSubstepsPerFrame;
            recordTimer.Restart();
            solver.Advance(Time.deltaTime);
            recordMilliseconds = recordTimer.Elapsed.TotalMilliseconds;
            if (twoWay)
                PushObstacles();
            FrameReport report = solver.LatestReport;
            if (report?.Summary != null && report.Frame != Statistics.Frame)
                Statistics = FluidStatistics.From(report, recordMilliseconds);
        }

        /// <summary>
        /// Writes an indirect draw's arguments from the live count on the GPU (the renderers): (indexCount, live, 0, 0, 0)
        /// for an instanced indexed draw, or with indexCount 0 (verticesPerParticle * live, 1, 0, 0) for a procedural one.
        /// The buffer holds five uints, GraphicsBuffer.Target.IndirectArguments | Target.Structured.
        /// </summary>
        public void WriteDrawArguments(GraphicsBuffer drawArguments, int indexCount, int verticesPerParticle = 0) =>
            solver?.WriteDrawArguments(drawArguments, indexCount, verticesPerParticle);

        void OnDestroy() => Release();

        /// <summary>Refills the box with the fluid's starting state.</summary>
        public void Restart() => Rebuild();

        FluidSettings SourceSettings() => settings != null ? settings.ToSettings() : new FluidSettings();

        bool SettingsChanged => settings != appliedAsset || (settings != null && !settings.Matches(applied));

        // The solver works in the box's frame, so world gravity turns with the box.
        FluidSettings InBoxFrame(FluidSettings world)
        {
            FluidSettings s = world.Clone();
            Vector3 g = Quaternion.Inverse(transform.rotation) * new Vector3(s.Gravity.X, s.Gravity.Y, s.Gravity.Z);
            s.Gravity = new System.Numerics.Vector3(g.x, g.y, g.z);
            return s;
        }

        // Marks the settings as seen, valid or not, so that a problem is reported once and retried only after an edit.
        void NoteApplied()
        {
            appliedAsset = settings;
            applied = SourceSettings();
            appliedRotation = transform.rotation;
        }

        Box BoxInItsFrame => new Box(System.Numerics.Vector3.Zero, new System.Numerics.Vector3(BoxSize.x, BoxSize.y, BoxSize.z));

        FluidScene CurrentScene()
        {
            Vector3 size = BoxSize;
            Vector3 lo = Vector3.Scale(Vector3.Min(fluidMin, fluidMax), size);
            Vector3 hi = Vector3.Scale(Vector3.Max(fluidMin, fluidMax), size);
            var scene = new FluidScene
            {
                Container = BoxInItsFrame,
                Jitter = jitter,
                Seed = seed,
                Settings = InBoxFrame(applied),
            };
            scene.Blocks.Add(new FluidBlock(new Box(new System.Numerics.Vector3(lo.x, lo.y, lo.z), new System.Numerics.Vector3(hi.x, hi.y, hi.z))));
            // Collected once here, when the particles are built: a frame pays nothing for them.
            foreach (FluidEmitter emitter in GetComponentsInChildren<FluidEmitter>())
                scene.Emitters.Add(emitter.InBoxOf(this, scene.Settings.ParticleSpacing));
            foreach (FluidDrain drain in GetComponentsInChildren<FluidDrain>())
                scene.Drains.Add(drain.InBoxOf(this));
            foreach (FluidObstacle obstacle in FluidObstacle.Enabled)
                if (obstacle.Belongs(this))
                    obstacle.ResetTracking();
            DescribeObstacles(0);
            uploadedColliders = colliders.Count;
            scene.Colliders.AddRange(colliders);
            scene.Capacity = capacity;
            return scene;
        }

        void DescribeObstacles(float deltaTime)
        {
            colliders.Clear();
            colliderOwners.Clear();
            twoWay = false;
            foreach (FluidObstacle obstacle in FluidObstacle.Enabled)
            {
                if (!obstacle.Belongs(this) || !obstacle.TryDescribe(this, deltaTime, out FluidCollider c))
                    continue;
                colliderOwners.Add(obstacle);
                colliders.Add(c);
                twoWay |= c.ReportsForce;
            }
        }

        // Where the obstacles are this frame, and how fast they move; false if the solver refused them. A scene that
        // has none, and had none, uploads nothing.
        bool FollowObstacles()
        {
            DescribeObstacles(Time.deltaTime);
            if (colliders.Count == 0 && uploadedColliders == 0)
                return true;
            try
            {
                solver.SetColliders(colliders);
                uploadedColliders = colliders.Count;
                return true;
            }
            catch (FluidSettingsException e)
            {
                Report(e.Problems);
                return false;
            }
        }

        // What the water gave each two-way obstacle over the frames reported since the last call, each frame's impulse
        // once, to its Rigidbody: the impulse of exactly the frame's simulated time, a frame or two late. The impulses
        // are per collider of the frames that earned them, so an obstacle enabled or disabled meanwhile shifts the
        // ones after it for those frames.
        void PushObstacles()
        {
            solver.TakeReportedImpulses(impulses, angularImpulses);
            for (int k = 0; k < colliders.Count; k++)
            {
                System.Numerics.Vector3 c = colliders[k].Center;
                colliderOwners[k].ApplyImpulse(this, impulses[k], angularImpulses[k], new Vector3(c.X, c.Y, c.Z));
            }
        }

        // What the particles were built from: a change of any of these refills the box.
        (Vector3, Vector3, Vector3, float, uint, float, FluidBackend, int) Describe()
        {
            float spacing = settings != null ? settings.particleSpacing : DefaultSpacing;
            return (BoxSize, fluidMin, fluidMax, jitter, seed, spacing, ChooseBackend(), capacity);
        }

        static readonly float DefaultSpacing = new FluidSettings().ParticleSpacing;

        /// <summary>
        /// What this platform lacks to run the package's kernels, or null: compute shaders with as many storage buffers
        /// and threads per group as the busiest kernel needs, indirect dispatch (every frame's work is sized on the GPU)
        /// and asynchronous readback (what a frame did arrives without a wait).
        /// </summary>
        public static string MissingComputeSupport =>
            !SystemInfo.supportsComputeShaders ? "compute shaders"
            : SystemInfo.maxComputeBufferInputsCompute < FluidShaders.MaxStorageBuffersPerKernel
                ? $"{FluidShaders.MaxStorageBuffersPerKernel} storage buffers per kernel (it has {SystemInfo.maxComputeBufferInputsCompute})"
            : SystemInfo.maxComputeWorkGroupSize < FluidShaders.MaxThreadsPerGroup
                ? $"{FluidShaders.MaxThreadsPerGroup} threads per group (it has {SystemInfo.maxComputeWorkGroupSize})"
            : !SystemInfo.supportsIndirectArgumentsBuffer ? "indirect dispatch"
            : !SystemInfo.supportsAsyncGPUReadback ? "asynchronous GPU readback"
            : null;

        FluidBackend ChooseBackend()
        {
            if (backend != FluidBackend.Automatic)
                return backend;
            if (MissingComputeSupport != null)
                return FluidBackend.Burst;
            if (FluidShaders.Find(out string missing) != null)
                return FluidBackend.ComputeShaders;
            // Once per problem, not per frame: Describe() asks every Update.
            if (missing != warnedMissing)
            {
                warnedMissing = missing;
                Debug.LogWarning($"Fluid Simulator '{name}': {missing}, so it runs the kernels on the CPU (Burst) instead of the compute shaders. Reinstall com.rill.sph to restore them.", this);
            }
            return FluidBackend.Burst;
        }

        static string warnedMissing;

        static ComputeShader[] RequireShaders() => FluidShaders.Find(out string missing) ?? throw new InvalidOperationException(
            $"the Compute Shaders backend needs the package's kernels, but {missing}. Reinstall com.rill.sph, or choose the Automatic or Burst backend.");

        void Rebuild()
        {
            Release();
            built = true;
            if ((transform.lossyScale - Vector3.one).sqrMagnitude > 1e-8f)
                Debug.LogWarning($"Fluid Simulator '{name}': its scale {transform.lossyScale} is not used, the box is Size = {size} m; " +
                                 "its children inherit the scale, which shears a turning obstacle. Leave the scale at (1, 1, 1).", this);
            builtFrom = Describe();
            NoteApplied();
            FluidScene scene = CurrentScene();
            if (!Report(scene.Validate()))
                return;
            try
            {
                solver = ChooseBackend() == FluidBackend.ComputeShaders
                    ? new ComputeShaderSolver(scene, RequireShaders())
                    : (IFluidSolver)new BurstSolver(scene);
            }
            // ArgumentException: Unity refuses a buffer, e.g. one larger than SystemInfo.maxGraphicsBufferSize.
            catch (Exception e) when (e is InvalidOperationException || e is ArgumentException)
            {
                Debug.LogError($"Fluid Simulator '{name}': {e.Message}", this);
                return;
            }
            running = scene.Settings;
            Statistics = default;
        }

        void ApplySettings()
        {
            NoteApplied();
            FluidSettings s = InBoxFrame(applied);
            if (!Report(s.Validate()))
                return;
            try
            {
                solver.ApplySettings(s);
                running = s;
            }
            catch (FluidSettingsException e)
            {
                Report(e.Problems);
            }
        }

        // Keeps the last valid settings running and says once what is wrong with the new ones.
        bool Report(IReadOnlyList<SettingsProblem> problems)
        {
            bool changed = problems.Count != Problems.Count;
            for (int i = 0; !changed && i < problems.Count; i++)
                changed = problems[i].ToString() != Problems[i].ToString();
            Problems = problems;
            if (changed && problems.Count > 0)
                Debug.LogError($"Fluid Simulator '{name}' cannot use these settings:\n  " + string.Join("\n  ", problems), this);
            return problems.Count == 0;
        }

        void Release()
        {
            solver?.Dispose();
            solver = null;
            built = false;
        }
    }
}
