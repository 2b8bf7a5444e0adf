using Rill.Sph.Core;
using UnityEngine;

namespace Rill.Sph
{
    /// <summary>FluidSolver on the package's compute shaders; the renderer draws from the solver's own buffers.</summary>
    sealed class ComputeShaderSolver : DeviceSolver
    {
        // The renderer's arguments buffer as the port sees it, kept while the renderer keeps the buffer.
        UnityComputeBuffer drawArguments;

        public ComputeShaderSolver(FluidScene scene, ComputeShader[] shaders) : base(new UnityComputeDevice(shaders), scene) { }

        public override string Name => "Compute shaders: " + solver.DeviceName;

        public override void WriteDrawArguments(GraphicsBuffer arguments, int indexCount, int verticesPerParticle)
        {
            if (drawArguments?.Buffer != arguments)
                drawArguments = new UnityComputeBuffer(arguments);
            solver.WriteDrawArguments(drawArguments, indexCount, verticesPerParticle);
        }
        public override GraphicsBuffer PositionBuffer => ((UnityComputeBuffer)solver.Positions).Buffer;
        public override GraphicsBuffer VelocityBuffer => ((UnityComputeBuffer)solver.Velocities).Buffer;
    }
}
