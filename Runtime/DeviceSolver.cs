using System.Collections.Generic;
using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph
{
    /// <summary>
    /// FluidSolver on a compute device: the frame path both backends share. They differ in the device and in how the
    /// particles and the draw arguments reach the renderer.
    /// </summary>
    abstract class DeviceSolver : IFluidSolver
    {
        readonly IComputeDevice device;
        protected readonly FluidSolver solver;

        protected DeviceSolver(IComputeDevice device, FluidScene scene)
        {
            this.device = device;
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

        public abstract string Name { get; }
        public int ParticleCount => solver.ParticleCount;
        public int MaxSubstepsPerFrame { set => solver.MaxSubstepsPerFrame = value; }
        public void ApplySettings(FluidSettings settings) => solver.ApplySettings(settings);
        public virtual void Advance(double gameSeconds) => solver.Advance(gameSeconds);
        public FrameReport LatestReport => solver.LatestReport;
        public void RequestSummary() => solver.RequestSummary();
        public void SetColliders(IReadOnlyList<FluidCollider> colliders) => solver.SetColliders(colliders);
        public void TakeReportedImpulses(System.Numerics.Vector3[] impulses, System.Numerics.Vector3[] angularImpulses)
            => solver.TakeReportedImpulses(impulses, angularImpulses);
        public abstract void WriteDrawArguments(GraphicsBuffer arguments, int indexCount, int verticesPerParticle);
        public abstract GraphicsBuffer PositionBuffer { get; }
        public abstract GraphicsBuffer VelocityBuffer { get; }

        public virtual void Dispose()
        {
            solver.Dispose();
            device.Dispose();
        }
    }
}
