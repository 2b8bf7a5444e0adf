namespace Rill.Sph.Core
{
    /// <summary>
    /// Shaders/Time/Integrate.compute: moves the particles, clamps them into the box as a safety net and
    /// counts every particle the clamp catches, and writes the state back for the next sort.
    /// </summary>
    public sealed class Integrator
    {
        readonly SubstepContext context;
        readonly IComputeShader shader;
        readonly int fixedKernel, adaptiveKernel, advectKernel;

        public Integrator(SubstepContext context)
        {
            this.context = context;
            shader = context.Device.LoadShader("Integrate");
            fixedKernel = shader.FindKernel("Integrate");
            adaptiveKernel = shader.FindKernel("IntegrateAdaptive");
            advectKernel = shader.FindKernel("Advect");
        }

        public void Bind(StepClock clock)
        {
            ParticleBuffers p = context.Particles;
            shader.SetConstantBuffer("FluidConstants", p.Constants);
            foreach (int kernel in new[] { fixedKernel, adaptiveKernel, advectKernel })
            {
                shader.SetBuffer(kernel, "SortedPositions", p.SortedPositions);
                shader.SetBuffer(kernel, "SortedVelocities", p.SortedVelocities);
                shader.SetBuffer(kernel, "SortedIds", p.SortedIds);
                shader.SetBuffer(kernel, "Densities", context.Densities);
                shader.SetBuffer(kernel, "Forces", context.Forces);
                shader.SetBuffer(kernel, "Positions", p.Positions);
                shader.SetBuffer(kernel, "Velocities", p.Velocities);
                shader.SetBuffer(kernel, "Ids", p.Ids);
                shader.SetBuffer(kernel, "Penetrations", context.Penetrations);
                if (clock != null)
                    shader.SetBuffer(kernel, "StepClock", clock.Clock);
            }
        }

        /// <summary>Symplectic Euler with a = f / rho + g, by TimeStep.</summary>
        public void IntegrateFixed() => shader.Dispatch(fixedKernel, context.Groups(shader, fixedKernel), 1, 1);

        /// <summary>Symplectic Euler with a = f / rho + g, by the dt on the clock.</summary>
        public void IntegrateClocked() => shader.Dispatch(adaptiveKernel, context.Groups(shader, adaptiveKernel), 1, 1);

        /// <summary>x += dt v by the dt on the clock, for methods that set v themselves.</summary>
        public void Advect() => shader.Dispatch(advectKernel, context.Groups(shader, advectKernel), 1, 1);
    }
}
