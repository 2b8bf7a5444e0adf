using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;

namespace Rill.Sph.Core
{
    /// <summary>
    /// A method's cbuffer, declared once: its fields in order, each a value of the settings (a setting of the method's
    /// table, or one derived from the settings) with a line of doc. The C# struct (Name.g.cs) and the HLSL cbuffer
    /// (Name.hlsl) are generated from it, as Unity's [GenerateHLSL] generates .cs.hlsl files (KernelConstantsTests;
    /// RILL_REGENERATE=1 rewrites them), and Pack fills the struct from the settings.
    /// </summary>
    public sealed class KernelConstants
    {
        public enum Kind { Float, Uint }

        public readonly struct Field
        {
            public readonly string Name, Doc;
            public readonly Kind Kind;
            readonly Func<FluidSettings, float> asFloat;
            readonly Func<FluidSettings, uint> asUint;

            Field(string name, Kind kind, Func<FluidSettings, float> asFloat, Func<FluidSettings, uint> asUint, string doc)
            {
                Name = name;
                Kind = kind;
                this.asFloat = asFloat;
                this.asUint = asUint;
                Doc = doc;
            }

            public static Field Float(string name, Func<FluidSettings, float> value, string doc) => new Field(name, Kind.Float, value, null, doc);

            public static Field Uint(string name, Func<FluidSettings, uint> value, string doc) => new Field(name, Kind.Uint, null, value, doc);

            /// <summary>The field's 32 bits for these settings.</summary>
            public uint Bits(FluidSettings settings) => Kind == Kind.Uint ? asUint(settings) : (uint)BitConverter.SingleToInt32Bits(asFloat(settings));
        }

        public readonly string Name;
        public readonly IReadOnlyList<Field> Fields;

        public KernelConstants(string name, params Field[] fields)
        {
            Name = name;
            Fields = fields;
        }

        /// <summary>Fields and padding: a whole number of 16-byte rows, as HLSL packs a cbuffer.</summary>
        public int PaddedCount => (Fields.Count + 3) / 4 * 4;

        /// <summary>The padding fields' names, after the fields: the struct's name, "Padding" and their index.</summary>
        public string PaddingName(int index) => $"{Name.Replace("Constants", "")}Padding{index}";

        /// <summary>The struct T (Name.g.cs) filled from the settings, field after field.</summary>
        public T Pack<T>(FluidSettings settings) where T : unmanaged
        {
            if (Marshal.SizeOf<T>() != 4 * PaddedCount)
                throw new InvalidOperationException($"{typeof(T).Name} holds {Marshal.SizeOf<T>()} bytes, {Name} declares {4 * PaddedCount}: " +
                                                    "regenerate it (RILL_REGENERATE=1, KernelConstantsTests)");
            Span<uint> words = stackalloc uint[PaddedCount];
            for (int i = 0; i < Fields.Count; i++)
                words[i] = Fields[i].Bits(settings);
            return MemoryMarshal.Read<T>(MemoryMarshal.AsBytes(words));
        }
    }
}
