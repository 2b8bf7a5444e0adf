using System;
using System.Numerics;

namespace Rill.Sph.Core
{
    /// <summary>
    /// Shaders/Time/TimeStep.compute: the substep's dt, chosen on the GPU after the non-pressure forces
    /// (the adaptive limits, or TimeStep when AdaptiveTimeStep is off), shortened to land on the frame's end,
    /// and the clock it advances (FrameSchedule.Clock). The kernels read dt from the clock, so no substep
    /// waits for the CPU.
    /// </summary>
    public sealed class StepClock
    {
        /// <summary>PARTICLES_PER_BLOCK of the shader.</summary>
        public const int ParticlesPerBlock = 256;

        readonly IComputeShader shader;
        readonly int reduceKernel, chooseKernel;
        readonly FrameSchedule frame;
        readonly int blocksSlot;

        public StepClock(SubstepContext context)
        {
            frame = context.Frame;
            shader = context.Device.LoadShader("TimeStep");
            reduceKernel = shader.FindKernel("ReduceMotion");
            chooseKernel = shader.FindKernel("ChooseTimeStep");
            int threads = shader.GetThreadGroupSizeX(reduceKernel);
            // A thread per block of ParticlesPerBlock particles, a group per threads blocks.
            blocksSlot = frame.AddSlot("motion blocks", FrameSchedule.Rule.PerLive, (uint)(ParticlesPerBlock * threads), groupSize: threads);
            IComputeBuffer maxima = context.Create(ComputeBufferKind.Structured, Math.Max(1, (context.Capacity + ParticlesPerBlock - 1) / ParticlesPerBlock), 16);
            PressureAccelerationPeak = context.Create(ComputeBufferKind.Structured, 1, sizeof(uint));
            PressureAccelerationPeak.SetData(new uint[1]);

            ParticleBuffers p = context.Particles;
            p.Bind(shader, reduceKernel, chooseKernel);
            shader.SetBuffer(reduceKernel, "SortedPositions", p.SortedPositions);
            shader.SetBuffer(reduceKernel, "SortedVelocities", p.SortedVelocities);
            shader.SetBuffer(reduceKernel, "Forces", context.Forces);
            shader.SetBuffer(reduceKernel, "Densities", context.Densities);
            shader.SetBuffer(reduceKernel, "MotionMaxima", maxima);
            shader.SetBuffer(chooseKernel, "MotionMaxima", maxima);
            shader.SetBuffer(chooseKernel, "StepClock", frame.Clock);
            shader.SetBuffer(chooseKernel, "PressureAccelerationPeak", PressureAccelerationPeak);
        }

        /// <summary>
        /// The largest |a|^2 that the last substep's pressure solve gave a particle, as float bits (a method that solves
        /// for its pressure writes it, Dfsph's MeasurePressureAcceleration): the force condition reads it with the
        /// non-pressure accelerations and clears it.
        /// </summary>
        public IComputeBuffer PressureAccelerationPeak { get; }

        /// <summary>
        /// Chooses this substep's dt from the sorted velocities and the forces of this substep, or with fixed steps
        /// advances the clock by TimeStep: the GPU keeps the time either way (emitters read it).
        /// </summary>
        public void Choose(bool adaptive)
        {
            if (adaptive)
                frame.Dispatch(shader, reduceKernel, blocksSlot);
            frame.Dispatch(shader, chooseKernel, frame.Single);
        }

        /// <summary>The clock's three rows (FrameSchedule.Clock); waits for the GPU.</summary>
        public static Vector4[] Read(FrameSchedule frame)
        {
            var clock = new Vector4[3];
            frame.Clock.GetData(clock);
            return clock;
        }
    }
}
