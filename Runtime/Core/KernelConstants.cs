using System;
using System.Collections.Generic;
using System.Numerics;
using System.Runtime.InteropServices;

namespace Rill.Sph.Core
{
    /// <summary>The kinds of a cbuffer's fields: 32-bit scalars, and float4s, which start a 16-byte row.</summary>
    public enum ConstantKind { Float, Uint, Float4 }

    /// <summary>
    /// A cbuffer, declared once: its fields in order, each a value computed from the inputs (a setting, or one derived
    /// from the settings and the scene) with a line of doc. The C# struct (Name.g.cs) and the HLSL cbuffer (Name.cs.hlsl)
    /// are generated from it, as Unity's [GenerateHLSL] generates .cs.hlsl files (KernelConstantsTests; RILL_REGENERATE=1
    /// rewrites them), and Pack fills the struct from the inputs.
    /// </summary>
    public sealed class KernelConstants<TInputs>
    {
        public readonly struct Field
        {
            public readonly string Name, Doc;
            public readonly ConstantKind Kind;
            readonly Func<TInputs, float> asFloat;
            readonly Func<TInputs, uint> asUint;
            readonly Func<TInputs, Vector4> asFloat4;

            Field(string name, ConstantKind kind, Func<TInputs, float> asFloat, Func<TInputs, uint> asUint, Func<TInputs, Vector4> asFloat4, string doc)
            {
                Name = name;
                Kind = kind;
                this.asFloat = asFloat;
                this.asUint = asUint;
                this.asFloat4 = asFloat4;
                Doc = doc;
            }

            public static Field Float(string name, Func<TInputs, float> value, string doc = null) => new Field(name, ConstantKind.Float, value, null, null, doc);

            public static Field Uint(string name, Func<TInputs, uint> value, string doc = null) => new Field(name, ConstantKind.Uint, null, value, null, doc);

            public static Field Float4(string name, Func<TInputs, Vector4> value, string doc = null) => new Field(name, ConstantKind.Float4, null, null, value, doc);

            public int Words => Kind == ConstantKind.Float4 ? 4 : 1;

            /// <summary>Writes the field's words for these inputs.</summary>
            public void Write(TInputs inputs, Span<uint> words)
            {
                switch (Kind)
                {
                    case ConstantKind.Uint: words[0] = asUint(inputs); break;
                    case ConstantKind.Float: words[0] = Bits(asFloat(inputs)); break;
                    default:
                        Vector4 v = asFloat4(inputs);
                        words[0] = Bits(v.X);
                        words[1] = Bits(v.Y);
                        words[2] = Bits(v.Z);
                        words[3] = Bits(v.W);
                        break;
                }
            }

            static uint Bits(float x) => (uint)BitConverter.SingleToInt32Bits(x);
        }

        public readonly string Name;
        public readonly IReadOnlyList<Field> Fields;

        /// <summary>Fields and padding, in 32-bit words: a whole number of 16-byte rows, as HLSL packs a cbuffer.</summary>
        public readonly int PaddedWords;

        /// <summary>The fields' own words, before the padding.</summary>
        public readonly int FieldWords;

        public KernelConstants(string name, params Field[] fields)
        {
            Name = name;
            Fields = fields;
            int words = 0;
            foreach (Field f in fields)
            {
                // HLSL starts a float4 on a new row; a gap before one would differ between the packings.
                if (f.Kind == ConstantKind.Float4 && words % 4 != 0)
                    throw new ArgumentException($"{name}.{f.Name}: a float4 must start a 16-byte row, after a multiple of four scalars");
                words += f.Words;
            }
            FieldWords = words;
            PaddedWords = (words + 3) / 4 * 4;
        }

        /// <summary>The padding fields' names, after the fields: the struct's name, "Padding" and their index.</summary>
        public string PaddingName(int index) => $"{Name.Replace("Constants", "")}Padding{index}";

        /// <summary>The struct T (Name.g.cs) filled from the inputs, field after field.</summary>
        public T Pack<T>(TInputs inputs) where T : unmanaged
        {
            if (Marshal.SizeOf<T>() != 4 * PaddedWords)
                throw new InvalidOperationException($"{typeof(T).Name} holds {Marshal.SizeOf<T>()} bytes, {Name} declares {4 * PaddedWords}: " +
                                                    "regenerate it (RILL_REGENERATE=1, KernelConstantsTests)");
            Span<uint> words = stackalloc uint[PaddedWords];
            for (int i = 0, at = 0; i < Fields.Count; at += Fields[i].Words, i++)
                Fields[i].Write(inputs, words.Slice(at, Fields[i].Words));
            return MemoryMarshal.Read<T>(MemoryMarshal.AsBytes(words));
        }
    }
}
