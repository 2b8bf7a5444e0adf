using System.Collections.Generic;
using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph
{
    /// <summary>The Burst solver, with its particles copied to GraphicsBuffers for drawing when there is a graphics device.</summary>
    sealed class BurstSolver : IFluidSolver
    {
        const int Float4 = 16;
        readonly BurstFluidSolver solver;

        public BurstSolver(FluidScene scene)
        {
            solver = new BurstFluidSolver(scene);
            // FluidRenderer reads StructuredBuffers in its vertex shader, which needs compute support;
            // without it (WebGL, -nographics) the Burst solver still runs, undrawn.
            if (!FluidRenderer.CanDraw)
                return;
            try
            {
                PositionBuffer = new GraphicsBuffer(GraphicsBuffer.Target.Structured, solver.ParticleCount, Float4);
                VelocityBuffer = new GraphicsBuffer(GraphicsBuffer.Target.Structured, solver.ParticleCount, Float4);
                Upload();
            }
            catch
            {
                Dispose();
                throw;
            }
        }

        public string Name => $"Burst: {SystemInfo.processorCount} CPU threads";
        public int ParticleCount => solver.ParticleCount;
        public double SimulatedTime => solver.SimulatedTime;
        public void ApplySettings(FluidSettings settings) => solver.ApplySettings(settings);

        public void Step(int substeps)
        {
            solver.Step(substeps);
            Upload();
        }

        public void WaitForCompletion() { }
        public ParticleState ReadState() => solver.ReadState();

        // BurstFluidSolver refuses a scene with colliders, so there are none to follow.
        public void SetColliders(IReadOnlyList<FluidCollider> colliders)
        {
            if (colliders.Count > 0)
                throw new FluidSettingsException(new[] { new SettingsProblem("colliders", $"{colliders.Count} Fluid Obstacles",
                    "none on the Burst solver; obstacles run on the Compute Shaders backend only") });
        }

        public void ReadColliderImpulses(System.Numerics.Vector3[] impulses, System.Numerics.Vector3[] angularImpulses)
        {
            for (int k = 0; k < impulses.Length; k++)
                impulses[k] = angularImpulses[k] = System.Numerics.Vector3.Zero;
        }
        public GraphicsBuffer PositionBuffer { get; }
        public GraphicsBuffer VelocityBuffer { get; }

        void Upload()
        {
            PositionBuffer?.SetData(solver.Positions);
            VelocityBuffer?.SetData(solver.Velocities);
        }

        public void Dispose()
        {
            solver.Dispose();
            PositionBuffer?.Release();
            VelocityBuffer?.Release();
        }
    }
}
