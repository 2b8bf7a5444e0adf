using System;
using System.IO;
using System.Linq;
using System.Text;
using System.Numerics;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The methods' cbuffers are declared once (KernelConstants, beside each method's settings table): the C# struct and the
    /// HLSL cbuffer are generated from the declaration. This test fails when a generated file differs and prints the
    /// expected text; RILL_REGENERATE=1 writes it instead. MirrorTests still checks the compiled layouts through SPIR-V.
    /// </summary>
    public class KernelConstantsTests
    {
        /// <summary>One declaration: where it is and where its files go, and its fields (padding included) in order.</summary>
        public sealed class Block
        {
            public string Name, Declaration, CSharp, Hlsl;
            public (string hlsl, string csharp, string name, string doc)[] Fields;
            public override string ToString() => Name;

            public static Block Of<T>(KernelConstants<T> k, string declaration, string csharp, string hlsl) => new Block
            {
                Name = k.Name, Declaration = declaration, CSharp = csharp, Hlsl = hlsl,
                Fields = k.Fields.Select(f => (Types[f.Kind].hlsl, Types[f.Kind].csharp, f.Name, f.Doc))
                    .Concat(Enumerable.Range(0, k.PaddedWords - k.FieldWords).Select(i => ("uint", "uint", k.PaddingName(i), (string)null)))
                    .ToArray(),
            };
        }

        static readonly System.Collections.Generic.Dictionary<ConstantKind, (string hlsl, string csharp)> Types = new System.Collections.Generic.Dictionary<ConstantKind, (string, string)>
        {
            [ConstantKind.Float] = ("float", "float"), [ConstantKind.Uint] = ("uint", "uint"), [ConstantKind.Float4] = ("float4", "Vector4"),
        };

        static readonly Block[] Blocks =
        {
            Block.Of(FluidConstants.Declaration, "FluidConstants.Declaration", "Runtime/Core/FluidConstants.g.cs", "Runtime/Shaders/Common/FluidConstants.cs.hlsl"),
            Block.Of(DfsphSettings.Constants, "DfsphSettings.Constants", "Runtime/Core/Methods/Dfsph/DfsphConstants.g.cs",
                "Runtime/Shaders/Methods/Dfsph/DfsphConstants.cs.hlsl"),
            Block.Of(WcsphSettings.Constants, "WcsphSettings.Constants", "Runtime/Core/Methods/Wcsph/WcsphConstants.g.cs",
                "Runtime/Shaders/Methods/Wcsph/WcsphConstants.cs.hlsl"),
        };

        static string Generated(Block b) =>
            $"Generated from Rill.Sph.Core.{b.Declaration} by KernelConstantsTests (RILL_REGENERATE=1 rewrites it); edit the declaration, not this file.";

        // A blank line between 16-byte rows, as the hand-written cbuffers had.
        static bool RowStart(Block b, int index)
        {
            int words = 0;
            for (int i = 0; i < index; i++)
                words += b.Fields[i].hlsl == "float4" ? 4 : 1;
            return index > 0 && words % 4 == 0 && (b.Fields[index].hlsl != "float4" || b.Fields[index - 1].hlsl != "float4");
        }

        public static string CSharp(Block b)
        {
            var text = new StringBuilder();
            bool vectors = b.Fields.Any(f => f.csharp == "Vector4");
            text.Append($"// {Generated(b)}\n{(vectors ? "using System.Numerics;\n" : "")}using System.Runtime.InteropServices;\n\nnamespace Rill.Sph.Core\n{{\n");
            text.Append($"    /// <summary>The cbuffer {b.Name} of {b.Hlsl.Replace("Runtime/", "")}, field for field.</summary>\n");
            text.Append($"    [StructLayout(LayoutKind.Sequential)]\n    public partial struct {b.Name}\n    {{\n");
            for (int i = 0; i < b.Fields.Length; i++)
            {
                var f = b.Fields[i];
                if (RowStart(b, i)) text.Append('\n');
                if (f.doc != null) text.Append($"        /// <summary>{Escape(f.doc)}</summary>\n");
                text.Append($"        public {f.csharp} {f.name};\n");
            }
            text.Append("    }\n}\n");
            return text.ToString();
        }

        public static string Hlsl(Block b)
        {
            string guard = "RILL_" + Regex.Replace(b.Name, "(?<=[a-z])(?=[A-Z])", "_").ToUpperInvariant() + "_CS_INCLUDED";
            var text = new StringBuilder();
            text.Append($"#ifndef {guard}\n#define {guard}\n\n// {Generated(b)}\ncbuffer {b.Name}\n{{\n");
            for (int i = 0; i < b.Fields.Length; i++)
            {
                var f = b.Fields[i];
                if (RowStart(b, i)) text.Append('\n');
                string declaration = $"    {f.hlsl,-6} {f.name};";
                text.Append(f.doc == null ? declaration : $"{declaration,-36}// {f.doc}").Append('\n');
            }
            text.Append("};\n\n#endif\n");
            return text.ToString();
        }

        static string Escape(string doc) => doc.Replace("&", "&amp;").Replace("<", "&lt;").Replace(">", "&gt;");

        [TestCaseSource(nameof(Blocks))]
        public void TheGeneratedStructAndCbufferAreTheDeclarations(Block b)
        {
            foreach (var (relative, expected) in new[] { (b.CSharp, CSharp(b)), (b.Hlsl, Hlsl(b)) })
            {
                string path = Path.Combine(PackageRoot.Path, relative);
                string held = File.Exists(path) ? File.ReadAllText(path) : null;
                if (held != expected && Environment.GetEnvironmentVariable("RILL_REGENERATE") == "1")
                {
                    File.WriteAllText(path, expected);
                    held = expected;
                }
                Assert.That(held, Is.EqualTo(expected), $"{relative} differs from {b.Declaration}; it should read:\n{expected}");
            }
        }

        /// <summary>Each field of the packed struct holds its declaration's value for settings unlike the defaults.</summary>
        [Test]
        public void PackWritesEachFieldFromItsDeclaration()
        {
            var settings = FluidSettings.Water(0.02f);
            settings.SmoothingRadius = 0.05f;
            settings.Dfsph.MaxDensityError = 2e-4f;
            settings.Dfsph.MaxIterations = 77;
            settings.Dfsph.ChebyshevStart = 3;
            settings.Wcsph.SoundSpeed = 12f;
            AssertFields(DfsphSettings.Constants, DfsphConstants.Create(settings), settings);
            AssertFields(WcsphSettings.Constants, WcsphConstants.Create(settings), settings);
            var container = new Box(Vector3.Zero, new Vector3(0.4f, 0.3f, 0.2f));
            var grid = new CellGrid(container, settings.SmoothingRadius);
            AssertFields(FluidConstants.Declaration, FluidConstants.Create(settings, container, grid, 1000, 3),
                new FluidConstants.Inputs(settings, container, grid, 1000, 3));
            Assert.That(FluidConstants.Create(settings, container, grid, 1000, 3).BoxMax, Is.EqualTo(new Vector4(0.4f, 0.3f, 0.2f, 0)));
            Assert.That(FluidConstants.Create(settings, container, grid, 1000, 3).ColliderCount, Is.EqualTo(3u));
            Assert.That(DfsphConstants.Create(settings).MaxIterations, Is.EqualTo(77u));
            Assert.That(DfsphConstants.Create(settings).SparseNeighbours, Is.EqualTo((uint)DfsphSettings.SparseNeighbours(2.5)));
            Assert.That(WcsphConstants.Create(settings).TaitStiffness, Is.EqualTo(settings.RestDensity * 144f / 7f).Within(1e-6).Percent);
        }

        static void AssertFields<T, TInputs>(KernelConstants<TInputs> k, T packed, TInputs inputs)
        {
            foreach (KernelConstants<TInputs>.Field f in k.Fields)
            {
                var expected = new uint[f.Words];
                f.Write(inputs, expected);
                object value = typeof(T).GetField(f.Name).GetValue(packed);
                uint[] bits = value switch
                {
                    float x => new[] { Bits(x) },
                    Vector4 v => new[] { Bits(v.X), Bits(v.Y), Bits(v.Z), Bits(v.W) },
                    _ => new[] { (uint)value },
                };
                Assert.That(bits, Is.EqualTo(expected), $"{k.Name}.{f.Name}");
            }
        }

        static uint Bits(float x) => (uint)BitConverter.SingleToInt32Bits(x);

        [Test]
        public void AFloat4MustStartARow()
        {
            var e = Assert.Throws<ArgumentException>(() => new KernelConstants<FluidSettings>("Bad",
                KernelConstants<FluidSettings>.Field.Float("A", s => 0), KernelConstants<FluidSettings>.Field.Float4("B", s => Vector4.Zero)));
            Assert.That(e.Message, Does.Contain("Bad.B").And.Contain("16-byte row"));
        }

        [Test]
        public void PackRefusesAStructOfAnotherSize()
        {
            var e = Assert.Throws<InvalidOperationException>(() => DfsphSettings.Constants.Pack<WcsphConstants>(new FluidSettings()));
            Assert.That(e.Message, Does.Contain("WcsphConstants holds 16 bytes").And.Contain("DfsphConstants declares 48").And.Contain("RILL_REGENERATE"));
        }
    }
}
