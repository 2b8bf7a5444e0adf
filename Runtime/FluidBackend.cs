using System;
using System.Collections.Generic;
using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph
{
    public enum FluidBackend
    {
        /// <summary>Compute shaders where the platform has them, the Burst solver elsewhere.</summary>
        Automatic,
        /// <summary>The HLSL kernels of Runtime/Shaders.</summary>
        ComputeShaders,
        /// <summary>The same equations on the CPU with Burst jobs.</summary>
        Burst,
    }

    /// <summary>What FluidSimulator needs of a solver, whichever backend runs it.</summary>
    interface IFluidSolver : IDisposable
    {
        string Name { get; }
        int ParticleCount { get; }
        double SimulatedTime { get; }
        void ApplySettings(FluidSettings settings);
        void Step(int substeps);
        /// <summary>Blocks until every substep asked for so far has finished.</summary>
        void WaitForCompletion();
        ParticleState ReadState();
        /// <summary>Replaces the colliders (FluidSolver.SetColliders); the Burst solver takes none.</summary>
        void SetColliders(IReadOnlyList<FluidCollider> colliders);
        /// <summary>The fluid's impulses on the colliders since the last call (FluidSolver.ReadColliderImpulses).</summary>
        void ReadColliderImpulses(System.Numerics.Vector3[] impulses, System.Numerics.Vector3[] angularImpulses);
        /// <summary>Particle positions and velocities for drawing (float4 xyz); null without a graphics device.</summary>
        GraphicsBuffer PositionBuffer { get; }
        GraphicsBuffer VelocityBuffer { get; }
    }
}
