using System;
using System.Collections.Generic;
using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph
{
    /// <summary>FluidSolver on the package's compute shaders.</summary>
    sealed class ComputeShaderSolver : IFluidSolver
    {
        readonly UnityComputeDevice device;
        readonly FluidSolver solver;
        readonly int[] one = new int[1];

        public ComputeShaderSolver(FluidScene scene, ComputeShader[] shaders)
        {
            device = new UnityComputeDevice(shaders);
            try
            {
                solver = new FluidSolver(device, scene);
            }
            catch
            {
                device.Dispose();
                throw;
            }
        }

        public string Name => "Compute shaders: " + device.Name;
        public int ParticleCount => solver.ParticleCount;
        public double SimulatedTime => solver.SimulatedTime;
        public void ApplySettings(FluidSettings settings) => solver.ApplySettings(settings);
        public void Step(int substeps) => solver.Step(substeps);
        public void WaitForCompletion() => solver.Ids.GetData(one);
        public ParticleState ReadState() => solver.ReadState();
        public void SetColliders(IReadOnlyList<FluidCollider> colliders) => solver.SetColliders(colliders);
        public void ReadColliderImpulses(System.Numerics.Vector3[] impulses, System.Numerics.Vector3[] angularImpulses)
            => solver.ReadColliderImpulses(impulses, angularImpulses);
        public GraphicsBuffer PositionBuffer => ((UnityComputeBuffer)solver.Positions).Buffer;
        public GraphicsBuffer VelocityBuffer => ((UnityComputeBuffer)solver.Velocities).Buffer;

        public void Dispose()
        {
            solver.Dispose();
            device.Dispose();
        }
    }
}
