namespace Rill.Sph
{
    /// <summary>How FluidRenderer draws the particles.</summary>
    public enum FluidRenderMode
    {
        /// <summary>One lit low-poly sphere per particle, coloured by speed: the default and the debug view.</summary>
        Spheres,
        /// <summary>A continuous liquid surface built in screen space, with reflection, refraction and absorption.</summary>
        Surface,
    }
}
