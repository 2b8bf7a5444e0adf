using System;
using System.Numerics;

namespace Rill.Sph.Core
{
    /// <summary>A double-precision 3-vector for the reference solver and diagnostics.</summary>
    public readonly struct Double3
    {
        public readonly double X, Y, Z;

        public Double3(double x, double y, double z)
        {
            X = x;
            Y = y;
            Z = z;
        }

        public Double3(Vector3 v) : this(v.X, v.Y, v.Z) { }
        public Double3(Vector4 v) : this(v.X, v.Y, v.Z) { }

        public static readonly Double3 Zero = default;

        public static Double3 operator +(Double3 a, Double3 b) => new Double3(a.X + b.X, a.Y + b.Y, a.Z + b.Z);
        public static Double3 operator -(Double3 a, Double3 b) => new Double3(a.X - b.X, a.Y - b.Y, a.Z - b.Z);
        public static Double3 operator -(Double3 a) => new Double3(-a.X, -a.Y, -a.Z);
        public static Double3 operator *(Double3 a, double s) => new Double3(a.X * s, a.Y * s, a.Z * s);
        public static Double3 operator *(double s, Double3 a) => a * s;
        public static Double3 operator /(Double3 a, double s) => new Double3(a.X / s, a.Y / s, a.Z / s);

        public static double Dot(Double3 a, Double3 b) => a.X * b.X + a.Y * b.Y + a.Z * b.Z;
        public static Double3 Cross(Double3 a, Double3 b) => new Double3(a.Y * b.Z - a.Z * b.Y, a.Z * b.X - a.X * b.Z, a.X * b.Y - a.Y * b.X);
        public double Length => Math.Sqrt(Dot(this, this));
        public double this[int axis] => axis == 0 ? X : axis == 1 ? Y : Z;

        public Vector3 ToVector3() => new Vector3((float)X, (float)Y, (float)Z);
        public override string ToString() => $"({X}, {Y}, {Z})";
    }
}
