using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The settings table of Documentation~/scene-format.md is generated from the settings tables: this test fails when
    /// the file's table differs and prints the expected text; RILL_REGENERATE=1 writes it into the file instead.
    /// </summary>
    public class SettingsDocTests
    {
        const string Begin = "<!-- generated from FluidSettings.Table, DfsphSettings.Table and WcsphSettings.Table by SettingsDocTests (RILL_REGENERATE=1 rewrites it) -->";
        const string End = "<!-- end of the generated settings -->";
        static string Doc => Path.Combine(PackageRoot.Path, "Documentation~", "scene-format.md");

        /// <summary>One row per setting, in the tables' order, each method block's rows after the block's own.</summary>
        public static string Table()
        {
            var text = new StringBuilder();
            text.Append("| field | meaning | allowed | default | read by |\n| --- | --- | --- | --- | --- |\n");
            Rows(text, "settings", FluidSettings.Table, null);
            return text.ToString();
        }

        static void Rows(StringBuilder text, string prefix, SettingsTable table, PressureMethod? readBy)
        {
            object defaults = table.Create();
            foreach (Setting row in table.Rows)
            {
                PressureMethod? method = row.ReadBy ?? readBy;
                string allowed = row.Allowed + (row.Rule != null ? "; " + row.Rule : "");
                string value = row is BlockSetting ? "" : Json(row.Echo(defaults));
                text.Append($"| `{prefix}.{row.Key}` | {Cell(row.Doc)} | {Cell(allowed)} | {value} | {(method?.ToString().ToLowerInvariant() ?? "all")} |\n");
                if (row is BlockSetting block) Rows(text, $"{prefix}.{row.Key}", block.Table, method);
            }
        }

        static string Cell(string text) => text.Replace("|", "\\|");

        static string Json(object value) => value switch
        {
            float f => Setting.Format(f),
            bool b => b ? "true" : "false",
            string s => $"`{s}`",
            float[] v => "[" + string.Join(", ", v.Select(Setting.Format)) + "]",
            _ => Convert.ToString(value, System.Globalization.CultureInfo.InvariantCulture),
        };

        /// <summary>The text between the markers, or null without them.</summary>
        static string Section(string doc)
        {
            int begin = doc.IndexOf(Begin, StringComparison.Ordinal), end = doc.IndexOf(End, StringComparison.Ordinal);
            return begin < 0 || end < begin ? null : doc.Substring(begin + Begin.Length + 1, end - begin - Begin.Length - 1);
        }

        [Test]
        public void TheSceneFormatsSettingsAreTheTables()
        {
            string doc = File.ReadAllText(Doc), expected = Table(), held = Section(doc);
            Assert.That(held, Is.Not.Null, $"scene-format.md lacks the markers {Begin} ... {End}");
            if (held != expected && Environment.GetEnvironmentVariable("RILL_REGENERATE") == "1")
            {
                File.WriteAllText(Doc, doc.Replace(Begin + "\n" + held, Begin + "\n" + expected));
                held = Section(File.ReadAllText(Doc));
            }
            Assert.That(held, Is.EqualTo(expected), "scene-format.md's settings differ from the tables; the table should read:\n" + expected);
        }

        [Test]
        public void TheGeneratedTableHasEverySettingAndItsDefault()
        {
            string[] lines = Table().Split('\n').Skip(2).Where(l => l.Length > 0).ToArray();
            Assert.That(lines, Has.Length.EqualTo(FluidSettings.Table.Rows.Count + DfsphSettings.Table.Rows.Count + WcsphSettings.Table.Rows.Count));
            Assert.That(lines, Has.Some.StartWith("| `settings.dfsph.maxDensityError` |").And.Some.Contains("| [1e-06, 0.1] | 0.0005 | dfsph |"));
            Assert.That(lines, Has.Some.StartWith("| `settings.gravity` |").And.Some.Contains("| [0, -9.81, 0] | all |"));
        }
    }
}
