using System;

namespace Rill.Sph.Core
{
    /// <summary>Whole-fluid measures of one particle state.</summary>
    public struct FluidDiagnostics
    {
        public int Particles;
        /// <summary>Mean and largest |rho / rho0 - 1| over the particles.</summary>
        public double MeanDensityError, MaxDensityError;
        /// <summary>
        /// Mean and largest compression max(rho / rho0 - 1, 0), as SPlisHSPlasH measures density error: a
        /// particle at a free surface has a cut-off kernel and a low density, which is no error.
        /// </summary>
        public double MeanCompression, MaxCompression;
        /// <summary>Particles of the fluid body the safety clamp caught since the start: a boundary that works has none.</summary>
        public long Penetrations;
        /// <summary>Spray particles (below 0.9 rho0) the clamp caught since the start: their collisions with the walls.</summary>
        public long SprayContacts;
        /// <summary>The part of Penetrations and SprayContacts found inside colliders.</summary>
        public long ColliderPenetrations, ColliderSprayContacts;
        public double MaxSpeed;
        public double KineticEnergy;
        public Double3 Momentum;
        /// <summary>Sum of m |v|: the scale against which momentum drift is judged.</summary>
        public double MomentumMagnitudeSum;
        public Double3 CenterOfMass;
        public int NanCount;
        public int OutsideCount;

        public static FluidDiagnostics Measure(ParticleState state, FluidSettings settings, Box container)
        {
            double m = settings.ParticleMass;
            var d = new FluidDiagnostics { Particles = state.Count, Penetrations = state.Penetrations, SprayContacts = state.SprayContacts,
                ColliderPenetrations = state.ColliderPenetrations, ColliderSprayContacts = state.ColliderSprayContacts };
            double densityErrorSum = 0, compressionSum = 0, kinetic = 0, magnitudes = 0;
            Double3 momentum = Double3.Zero, moment = Double3.Zero;
            int finite = 0;
            for (int i = 0; i < state.Count; i++)
            {
                var x = new Double3(state.Positions[i]);
                var v = new Double3(state.Velocities[i]);
                double rho = state.Densities[i];
                if (!IsFinite(x) || !IsFinite(v) || double.IsNaN(rho) || double.IsInfinity(rho))
                {
                    d.NanCount++;
                    continue;
                }
                finite++;
                if (!container.Contains(x.ToVector3()))
                    d.OutsideCount++;

                double error = Math.Abs(rho / settings.RestDensity - 1.0);
                densityErrorSum += error;
                d.MaxDensityError = Math.Max(d.MaxDensityError, error);
                double compression = Math.Max(rho / settings.RestDensity - 1.0, 0.0);
                compressionSum += compression;
                d.MaxCompression = Math.Max(d.MaxCompression, compression);
                double speed = v.Length;
                d.MaxSpeed = Math.Max(d.MaxSpeed, speed);
                kinetic += 0.5 * m * speed * speed;
                momentum += m * v;
                magnitudes += m * speed;
                moment += x;
            }
            d.MeanDensityError = finite > 0 ? densityErrorSum / finite : 0;
            d.MeanCompression = finite > 0 ? compressionSum / finite : 0;
            d.KineticEnergy = kinetic;
            d.Momentum = momentum;
            d.MomentumMagnitudeSum = magnitudes;
            d.CenterOfMass = finite > 0 ? moment / finite : Double3.Zero;
            return d;
        }

        static bool IsFinite(Double3 v)
            => !(double.IsNaN(v.X) || double.IsNaN(v.Y) || double.IsNaN(v.Z) ||
                 double.IsInfinity(v.X) || double.IsInfinity(v.Y) || double.IsInfinity(v.Z));
    }
}
