using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph
{
    /// <summary>
    /// FluidSolver on the CPU (BurstComputeDevice). Where there is a graphics device, each frame copies the particles
    /// and the draw arguments into GraphicsBuffers for the renderer; without one (WebGL, -nographics) it runs undrawn.
    /// </summary>
    sealed class BurstSolver : DeviceSolver
    {
        const int Float4 = 16, DrawArgumentCount = 5;
        readonly System.Numerics.Vector4[] positions, velocities;
        readonly uint[] drawValues = new uint[DrawArgumentCount];
        // The CPU device's copy of the draw arguments, which FluidSolver writes from the live count.
        readonly IComputeBuffer drawArguments;

        public BurstSolver(FluidScene scene) : this(new BurstComputeDevice(), scene) { }

        BurstSolver(BurstComputeDevice device, FluidScene scene) : base(device, scene)
        {
            try
            {
                drawArguments = device.CreateBuffer(ComputeBufferKind.Structured, DrawArgumentCount, sizeof(uint));
                // FluidRenderer reads StructuredBuffers in its vertex shader, which needs compute support.
                if (!FluidRenderer.CanDraw)
                    return;
                int capacity = solver.Positions.Count;
                positions = new System.Numerics.Vector4[capacity];
                velocities = new System.Numerics.Vector4[capacity];
                PositionBuffer = new GraphicsBuffer(GraphicsBuffer.Target.Structured, capacity, Float4);
                VelocityBuffer = new GraphicsBuffer(GraphicsBuffer.Target.Structured, capacity, Float4);
                Upload();
            }
            catch
            {
                Dispose();
                throw;
            }
        }

        public override string Name => "Burst: " + solver.DeviceName;
        public override GraphicsBuffer PositionBuffer { get; }
        public override GraphicsBuffer VelocityBuffer { get; }

        public override void Advance(double gameSeconds)
        {
            base.Advance(gameSeconds);
            Upload();
        }

        public override void WriteDrawArguments(GraphicsBuffer arguments, int indexCount, int verticesPerParticle)
        {
            solver.WriteDrawArguments(drawArguments, indexCount, verticesPerParticle);
            drawArguments.GetData(drawValues);
            arguments.SetData(drawValues);
        }

        void Upload()
        {
            if (PositionBuffer == null) return;
            solver.Positions.GetData(positions);
            solver.Velocities.GetData(velocities);
            PositionBuffer.SetData(positions);
            VelocityBuffer.SetData(velocities);
        }

        public override void Dispose()
        {
            drawArguments?.Dispose();
            base.Dispose();
            PositionBuffer?.Release();
            VelocityBuffer?.Release();
        }
    }
}
