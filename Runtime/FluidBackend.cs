using System;
using System.Collections.Generic;
using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph
{
    public enum FluidBackend
    {
        /// <summary>Compute shaders where the platform has them, the CPU (Burst) elsewhere.</summary>
        Automatic,
        /// <summary>The HLSL kernels of Runtime/Shaders.</summary>
        ComputeShaders,
        /// <summary>The same kernels on the CPU: FluidSolver on BurstComputeDevice, each kernel a Burst job.</summary>
        Burst,
    }

    /// <summary>What FluidSimulator needs of a solver, whichever backend runs it: a frame at a time, nothing waited for.</summary>
    interface IFluidSolver : IDisposable
    {
        string Name { get; }
        /// <summary>The live particles as of the newest report.</summary>
        int ParticleCount { get; }
        /// <summary>The most substeps one frame records (FluidSolver.MaxSubstepsPerFrame).</summary>
        int MaxSubstepsPerFrame { set; }
        void ApplySettings(FluidSettings settings);
        /// <summary>Simulates a frame of gameSeconds (FluidSolver.Advance).</summary>
        void Advance(double gameSeconds);
        /// <summary>What the newest frame that has reported did; null before the first.</summary>
        FrameReport LatestReport { get; }
        /// <summary>Asks for the next frame's report to carry a FluidSummary.</summary>
        void RequestSummary();
        /// <summary>Replaces the colliders (FluidSolver.SetColliders).</summary>
        void SetColliders(IReadOnlyList<FluidCollider> colliders);
        /// <summary>The fluid's impulses on the colliders over the frames reported since the last call (FluidSolver.TakeReportedImpulses).</summary>
        void TakeReportedImpulses(System.Numerics.Vector3[] impulses, System.Numerics.Vector3[] angularImpulses);
        /// <summary>An indirect draw's arguments from the live count (FluidSolver.WriteDrawArguments), into a buffer of five uints.</summary>
        void WriteDrawArguments(GraphicsBuffer drawArguments, int indexCount, int verticesPerParticle);
        /// <summary>Particle positions and velocities for drawing (float4 xyz); null without a graphics device.</summary>
        GraphicsBuffer PositionBuffer { get; }
        GraphicsBuffer VelocityBuffer { get; }
    }
}
