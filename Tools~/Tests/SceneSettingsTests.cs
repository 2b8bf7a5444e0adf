using System;
using System.Collections.Generic;
using System.Linq;
using System.Text.Json;
using NUnit.Framework;
using Rill.Sph.Core;
using Rill.Sph.Host.Cli;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The scene reader and report.json's settings follow the settings tables: every row's key reads its field, a value
    /// of the wrong type is refused naming the field, one outside the row's range is refused naming the parameter
    /// (exit code 2 of rill run), and the report writes back every key.
    /// </summary>
    public class SceneSettingsTests
    {
        static SceneFile.Loaded Read(string settings) =>
            SceneFile.Parse(JsonDocument.Parse("{ \"container\": { \"min\": [0, 0, 0], \"max\": [0.5, 0.5, 0.5] }, " +
                "\"blocks\": [ { \"min\": [0, 0, 0], \"max\": [0.1, 0.1, 0.1] } ], \"settings\": " + settings + " }").RootElement, "scene", "scene.json");

        /// <summary>(the JSON key path, the parameter Validate names, the method whose block it is, the row) for every row.</summary>
        static IEnumerable<(string path, string parameter, PressureMethod method, Setting row)> Rows()
        {
            foreach (Setting row in FluidSettings.Table.Rows)
                if (row is BlockSetting block)
                    foreach (Setting inner in block.Table.Rows)
                        yield return ($"{row.Key}.{inner.Key}", $"{row.Name}.{inner.Name}", block.ReadBy.Value, inner);
                else
                    yield return (row.Key, row.Name, PressureMethod.Dfsph, row);
        }

        static string Nest(string path, string value, PressureMethod method)
        {
            string[] keys = path.Split('.');
            string runs = $"\"method\": \"{method.ToString().ToLowerInvariant()}\"";
            return keys.Length == 1
                ? $"{{ {(keys[0] == "method" ? "" : runs + ", ")}\"{keys[0]}\": {value} }}"
                : $"{{ {runs}, \"{keys[0]}\": {{ \"{keys[1]}\": {value} }} }}";
        }

        /// <summary>A valid value other than the default, as JSON, and how the report writes it.</summary>
        static (string json, object echo) Other(Setting row, object defaults)
        {
            switch (row)
            {
                case NumberSetting n:
                    // Halfway between the default and the lower end, or above a default at the lower end: inside, and not the default.
                    float d = n.Value(defaults);
                    float x = d > n.Range.Lower ? 0.5f * (d + n.Range.Lower) : n.Range.Bounded ? 0.5f * (d + n.Range.Upper) : d + 1;
                    Assert.That(n.Range.Contains(x) && x != n.Value(defaults), Is.True, $"{n.Name}: {x}");
                    return (Setting.Format(x), x);
                case IntegerSetting i:
                    int k = i.Value(defaults) + 1 <= i.Max(defaults) ? i.Value(defaults) + 1 : i.Value(defaults) - 1;
                    return (k.ToString(), k);
                case FlagSetting f:
                    return (f.Value(defaults) ? "false" : "true", !f.Value(defaults));
                case VectorSetting _:
                    return ("[1, 2, -3]", new[] { 1f, 2f, -3f });
                default:
                    throw new AssertionException($"{row.GetType().Name}: teach this test its values");
            }
        }

        static object Block(FluidSettings s, string path) => path.Contains('.') ? ((BlockSetting)FluidSettings.Table.Find(path.Split('.')[0])).Get(s) : s;

        [Test]
        public void EveryKeyReadsItsFieldAndTheReportWritesItBack()
        {
            foreach (var (path, _, method, row) in Rows())
            {
                if (row is ChoiceSetting) continue;
                var (json, echo) = Other(row, Block(new FluidSettings(), path));
                FluidSettings read = Read(Nest(path, json, method)).Scene.Settings;
                Assert.That(row.Echo(Block(read, path)), Is.EqualTo(echo), path);
                Dictionary<string, object> report = Report.Settings(read);
                object written = path.Contains('.') ? ((Dictionary<string, object>)report[path.Split('.')[0]])[path.Split('.')[1]] : report[path];
                Assert.That(written, Is.EqualTo(echo), $"report.json's settings.{path}");
            }
            Assert.That(Read("{ \"sort\": \"bitonic\" }").Scene.Settings.Sort, Is.EqualTo(NeighbourSort.Bitonic));
            Assert.That(Read("{ \"method\": \"wcsph\" }").Scene.Settings.Method, Is.EqualTo(PressureMethod.Wcsph));
        }

        [Test]
        public void AValueOfTheWrongTypeIsRefusedNamingTheField()
        {
            foreach (var (path, _, method, row) in Rows())
            {
                string wrong = row is ChoiceSetting ? "3" : "\"text\"";
                var error = Assert.Throws<UsageException>(() => Read(Nest(path, wrong, method)), path);
                Assert.That(error.Message, Does.StartWith($"scene.json: 'settings.{path}'"), path);
            }
            Assert.That(Assert.Throws<UsageException>(() => Read("{ \"sort\": \"Counting\" }")).Message,
                Is.EqualTo("scene.json: 'settings.sort' = 'Counting': must be \"counting\" or \"bitonic\""));
            Assert.That(Assert.Throws<UsageException>(() => Read("{ \"dfsph\": { \"warmstart\": 1 } }")).Message, Does.Contain("unknown field 'warmstart' in 'settings.dfsph'"));
        }

        [Test]
        public void AValueOutsideItsRangeIsRefusedNamingTheParameter()
        {
            foreach (var (path, parameter, method, row) in Rows())
            {
                string outside = row switch
                {
                    NumberSetting n => n.Range.LowerOpen ? Setting.Format(n.Range.Lower) : Setting.Format(n.Range.Lower - Math.Max(1, Math.Abs(n.Range.Lower))),
                    IntegerSetting i => i.Min > 0 ? "0" : "4000000000",
                    _ => null,
                };
                if (outside == null) continue;
                var error = Assert.Throws<UsageException>(() => Read(Nest(path, outside, method)), path);
                Assert.That(error.Message, Does.StartWith("scene.json: invalid scene:").And.Contain($"{parameter} = "), path);
            }
        }
    }
}
