using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The preset assets every prefab and sample points at hold exactly the core's presets, written as Unity writes
    /// FluidSettingsAsset: one line per row of FluidSettings.Table under its key, the method blocks' rows under their C#
    /// names, enums and bools as integers. The body is generated from the table; a difference fails and prints the
    /// expected text, and RILL_REGENERATE=1 writes it into the asset instead (the header, Unity's own fields, is kept).
    /// </summary>
    public class PresetAssetTests
    {
        const string HeaderEnd = "  m_EditorClassIdentifier: \n";

        static IEnumerable<TestCaseData> Presets()
        {
            yield return new TestCaseData("Runtime/Settings/Water.asset", FluidSettings.Water()).SetName("WaterAssetIsFluidSettingsWater");
            yield return new TestCaseData("Runtime/Settings/Honey.asset", FluidSettings.Honey()).SetName("HoneyAssetIsFluidSettingsHoney");
        }

        /// <summary>The asset's fields after Unity's own, as Unity serializes them.</summary>
        public static string Body(FluidSettings preset)
        {
            var text = new StringBuilder();
            foreach (Setting row in FluidSettings.Table.Rows)
                if (row is BlockSetting block)
                {
                    text.Append($"  {row.Key}:\n");
                    foreach (Setting inner in block.Table.Rows)
                        text.Append($"    {inner.Name}: {Value(inner, block.Get(preset))}\n");
                }
                else text.Append($"  {row.Key}: {Value(row, preset)}\n");
            return text.ToString();
        }

        static string Value(Setting row, object block) => row switch
        {
            NumberSetting n => n.Value(block).ToString("R", CultureInfo.InvariantCulture),
            IntegerSetting i => i.Value(block).ToString(CultureInfo.InvariantCulture),
            FlagSetting f => f.Value(block) ? "1" : "0",
            ChoiceSetting c => c.Get(block).ToString(CultureInfo.InvariantCulture),
            VectorSetting v => string.Format(CultureInfo.InvariantCulture, "{{x: {0:R}, y: {1:R}, z: {2:R}}}", v.Value(block).X, v.Value(block).Y, v.Value(block).Z),
            _ => throw new AssertionException($"{row.GetType().Name}: teach the preset writer this kind of setting"),
        };

        [TestCaseSource(nameof(Presets))]
        public void PresetAssetHoldsTheCorePreset(string asset, FluidSettings preset)
        {
            string path = Path.Combine(PackageRoot.Path, asset), text = File.ReadAllText(path);
            var problems = new List<string>();
            Assert.That(UnityYaml.Parse(asset, text, problems), Has.Count.EqualTo(1));
            Assert.That(problems, Is.Empty);
            int header = text.IndexOf(HeaderEnd, StringComparison.Ordinal);
            Assert.That(header, Is.GreaterThan(0), $"{asset}: no m_EditorClassIdentifier line");
            string held = text.Substring(header + HeaderEnd.Length), expected = Body(preset);
            if (held != expected && Environment.GetEnvironmentVariable("RILL_REGENERATE") == "1")
            {
                File.WriteAllText(path, text.Substring(0, header + HeaderEnd.Length) + expected);
                held = expected;
            }
            Assert.That(held, Is.EqualTo(expected), $"{asset} differs from the preset; its fields should read:\n{expected}");
        }

        [Test]
        public void TheBodyShowsEveryValue()
        {
            FluidSettings honey = FluidSettings.Honey();
            honey.Dfsph.WarmStart = 0.5f;
            honey.Gravity.Z = 2;
            string body = Body(honey);
            Assert.That(body, Does.Contain("  viscosity: 10\n").And.Contain("    WarmStart: 0.5\n").And.Contain("  gravity: {x: 0, y: -9.81, z: 2}\n"));
            Assert.That(body.Split('\n'), Has.Length.EqualTo(FluidSettings.Table.Rows.Count + DfsphSettings.Table.Rows.Count + WcsphSettings.Table.Rows.Count + 1));
        }
    }
}
