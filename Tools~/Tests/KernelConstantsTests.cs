using System;
using System.IO;
using System.Linq;
using System.Text;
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
        public sealed class Block
        {
            public KernelConstants Constants;
            public string Owner, CSharp, Hlsl;
            public override string ToString() => Constants.Name;
        }

        static readonly Block[] Blocks =
        {
            new Block { Constants = DfsphSettings.Constants, Owner = nameof(DfsphSettings), CSharp = "Runtime/Core/Methods/Dfsph/DfsphConstants.g.cs",
                        Hlsl = "Runtime/Shaders/Methods/Dfsph/DfsphConstants.hlsl" },
            new Block { Constants = WcsphSettings.Constants, Owner = nameof(WcsphSettings), CSharp = "Runtime/Core/Methods/Wcsph/WcsphConstants.g.cs",
                        Hlsl = "Runtime/Shaders/Methods/Wcsph/WcsphConstants.hlsl" },
        };

        static string Generated(Block b) =>
            $"Generated from Rill.Sph.Core.{b.Owner}.Constants by KernelConstantsTests (RILL_REGENERATE=1 rewrites it); edit the declaration, not this file.";

        static (string type, string name, string doc)[] Fields(KernelConstants k) =>
            k.Fields.Select(f => (f.Kind == KernelConstants.Kind.Float ? "float" : "uint", f.Name, f.Doc))
                .Concat(Enumerable.Range(0, k.PaddedCount - k.Fields.Count).Select(i => ("uint", k.PaddingName(i), (string)null)))
                .ToArray();

        public static string CSharp(Block b)
        {
            var text = new StringBuilder();
            text.Append($"// {Generated(b)}\nusing System.Runtime.InteropServices;\n\nnamespace Rill.Sph.Core\n{{\n");
            text.Append($"    /// <summary>The cbuffer {b.Constants.Name} of {b.Hlsl.Replace("Runtime/", "")}, field for field.</summary>\n");
            text.Append($"    [StructLayout(LayoutKind.Sequential)]\n    public partial struct {b.Constants.Name}\n    {{\n");
            var fields = Fields(b.Constants);
            for (int i = 0; i < fields.Length; i++)
            {
                if (i > 0 && i % 4 == 0) text.Append('\n');
                if (fields[i].doc != null) text.Append($"        /// <summary>{Escape(fields[i].doc)}</summary>\n");
                text.Append($"        public {fields[i].type} {fields[i].name};\n");
            }
            text.Append("    }\n}\n");
            return text.ToString();
        }

        public static string Hlsl(Block b)
        {
            string guard = "RILL_" + Regex.Replace(b.Constants.Name, "(?<=[a-z])(?=[A-Z])", "_").ToUpperInvariant() + "_INCLUDED";
            var text = new StringBuilder();
            text.Append($"#ifndef {guard}\n#define {guard}\n\n// {Generated(b)}\ncbuffer {b.Constants.Name}\n{{\n");
            var fields = Fields(b.Constants);
            for (int i = 0; i < fields.Length; i++)
            {
                if (i > 0 && i % 4 == 0) text.Append('\n');
                string declaration = $"    {fields[i].type,-5} {fields[i].name};";
                text.Append(fields[i].doc == null ? declaration : $"{declaration,-36}// {fields[i].doc}").Append('\n');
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
                Assert.That(held, Is.EqualTo(expected), $"{relative} differs from {b.Owner}.Constants; it should read:\n{expected}");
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
            Assert.That(DfsphConstants.Create(settings).MaxIterations, Is.EqualTo(77u));
            Assert.That(DfsphConstants.Create(settings).SparseNeighbours, Is.EqualTo((uint)DfsphSettings.SparseNeighbours(2.5)));
            Assert.That(WcsphConstants.Create(settings).TaitStiffness, Is.EqualTo(settings.RestDensity * 144f / 7f).Within(1e-6).Percent);
        }

        static void AssertFields<T>(KernelConstants k, T packed, FluidSettings settings)
        {
            foreach (KernelConstants.Field f in k.Fields)
            {
                object value = typeof(T).GetField(f.Name).GetValue(packed);
                uint bits = value is float x ? (uint)BitConverter.SingleToInt32Bits(x) : (uint)value;
                Assert.That(bits, Is.EqualTo(f.Bits(settings)), $"{k.Name}.{f.Name}");
            }
        }

        [Test]
        public void PackRefusesAStructOfAnotherSize()
        {
            var e = Assert.Throws<InvalidOperationException>(() => DfsphSettings.Constants.Pack<WcsphConstants>(new FluidSettings()));
            Assert.That(e.Message, Does.Contain("WcsphConstants holds 16 bytes").And.Contain("DfsphConstants declares 48").And.Contain("RILL_REGENERATE"));
        }
    }
}
