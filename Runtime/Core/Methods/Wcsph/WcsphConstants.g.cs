// Generated from Rill.Sph.Core.WcsphSettings.Constants by KernelConstantsTests (RILL_REGENERATE=1 rewrites it); edit the declaration, not this file.
using System.Runtime.InteropServices;

namespace Rill.Sph.Core
{
    /// <summary>The cbuffer WcsphConstants of Shaders/Methods/Wcsph/WcsphConstants.cs.hlsl, field for field.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public partial struct WcsphConstants
    {
        /// <summary>B = rho0 c^2 / 7</summary>
        public float TaitStiffness;
        public uint WcsphPadding0;
        public uint WcsphPadding1;
        public uint WcsphPadding2;
    }
}
