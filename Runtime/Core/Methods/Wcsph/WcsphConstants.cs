using System.Runtime.InteropServices;

namespace Rill.Sph.Core
{
    /// <summary>The cbuffer WcsphConstants of Shaders/Methods/Wcsph/WcsphConstants.hlsl, field for field.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct WcsphConstants
    {
        public float TaitStiffness;
        public float WcsphPadding0;
        public float WcsphPadding1;
        public float WcsphPadding2;

        public static WcsphConstants Create(FluidSettings s) => new WcsphConstants { TaitStiffness = s.Wcsph.TaitStiffness(s.RestDensity) };
    }
}
