namespace Rill.Sph.Core
{
    public partial struct WcsphConstants
    {
        public static WcsphConstants Create(FluidSettings settings) => WcsphSettings.Constants.Pack<WcsphConstants>(settings);
    }
}
