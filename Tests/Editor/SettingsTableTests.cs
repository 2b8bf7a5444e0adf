using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests
{
    /// <summary>
    /// Each settings block's table holds one row per public field, and each row reads and writes its own field: a row that
    /// reads another field, or a field without a row, would make SameAs, the scene reader, the report and the inspector
    /// miss a setting (a Dfsph setting that SameAs forgets never reaches a running simulator from the inspector).
    /// </summary>
    public class SettingsTableTests
    {
        static IEnumerable<TestCaseData> Tables()
        {
            yield return new TestCaseData(typeof(FluidSettings), FluidSettings.Table).SetName("FluidSettingsTable");
            yield return new TestCaseData(typeof(DfsphSettings), DfsphSettings.Table).SetName("DfsphSettingsTable");
            yield return new TestCaseData(typeof(WcsphSettings), WcsphSettings.Table).SetName("WcsphSettingsTable");
        }

        static FieldInfo[] Fields(Type block) => block.GetFields(BindingFlags.Public | BindingFlags.Instance);

        [TestCaseSource(nameof(Tables))]
        public void EveryFieldHasOneRowInItsOrder(Type block, SettingsTable table)
        {
            Assert.That(table.Rows.Select(r => r.Name), Is.EqualTo(Fields(block).Select(f => f.Name)));
            Assert.That(table.Create(), Is.TypeOf(block));
        }

        /// <summary>A value other than this one, whatever the field's type; a block gets its first row changed.</summary>
        static object Changed(object value)
        {
            switch (value)
            {
                case float f: return f + 0.5f;
                case int i: return i + 1;
                case bool b: return !b;
                case System.Numerics.Vector3 v: return v + System.Numerics.Vector3.UnitX;
                case Enum e:
                    Array values = Enum.GetValues(e.GetType());
                    return values.GetValue((Array.IndexOf(values, e) + 1) % values.Length);
                case DfsphSettings _:
                case WcsphSettings _:
                    object copy = value.GetType().GetMethod("Clone").Invoke(value, null);
                    FieldInfo first = Fields(value.GetType())[0];
                    first.SetValue(copy, Changed(first.GetValue(copy)));
                    return copy;
                default: throw new AssertionException($"{value?.GetType().Name}: teach this test to change it");
            }
        }

        [TestCaseSource(nameof(Tables))]
        public void EachRowComparesAndCopiesItsOwnField(Type block, SettingsTable table)
        {
            object defaults = table.Create();
            Assert.That(table.Same(defaults, table.Create()), Is.True);
            foreach (FieldInfo field in Fields(block))
            {
                object changed = table.Create();
                field.SetValue(changed, Changed(field.GetValue(changed)));
                Assert.That(table.Same(changed, defaults), Is.False, $"the table misses {block.Name}.{field.Name}");
                foreach (Setting row in table.Rows)
                    Assert.That(row.Same(changed, defaults), Is.EqualTo(row.Name != field.Name), $"row {row.Name} with {field.Name} changed");

                object copy = table.Create();
                table.Copy(changed, copy);
                Assert.That(table.Same(copy, changed), Is.True, $"Copy misses {block.Name}.{field.Name}");
                Assert.That(table.Echo(copy, null)[char.ToLowerInvariant(field.Name[0]) + field.Name.Substring(1)],
                    Is.EqualTo(table.Echo(changed, null)[table.Rows.Single(r => r.Name == field.Name).Key]));
            }
        }

        [Test]
        public void SameAsAndCloneCoverEveryField()
        {
            var defaults = new FluidSettings();
            foreach (FieldInfo field in Fields(typeof(FluidSettings)))
            {
                FluidSettings changed = defaults.Clone();
                field.SetValue(changed, Changed(field.GetValue(changed)));
                Assert.That(changed.SameAs(defaults), Is.False, $"SameAs misses FluidSettings.{field.Name}");
                Assert.That(changed.Clone().SameAs(changed), Is.True, $"Clone misses FluidSettings.{field.Name}");
            }
            foreach (FieldInfo field in Fields(typeof(DfsphSettings)))
            {
                DfsphSettings changed = defaults.Dfsph.Clone();
                field.SetValue(changed, Changed(field.GetValue(changed)));
                Assert.That(changed.SameAs(defaults.Dfsph), Is.False, $"SameAs misses DfsphSettings.{field.Name}");
            }
            FluidSettings clone = defaults.Clone();
            Assert.That(clone.Dfsph, Is.Not.SameAs(defaults.Dfsph));
            Assert.That(clone.Wcsph, Is.Not.SameAs(defaults.Wcsph));
        }

        static IEnumerable<TestCaseData> Numbers() =>
            new[] { ("", FluidSettings.Table, (Func<FluidSettings, object>)(s => s)), ("Dfsph.", DfsphSettings.Table, s => s.Dfsph), ("Wcsph.", WcsphSettings.Table, s => s.Wcsph) }
                .SelectMany(t => t.Item2.Rows.OfType<NumberSetting>().Select(r => new TestCaseData(t.Item1, r, t.Item3).SetName($"{t.Item1}{r.Name}RefusesWhatItsRangeExcludes")));

        /// <summary>The method of the block, so that its block is checked, with the adaptive step, so that no fixed-step limit interferes.</summary>
        static FluidSettings Running(string prefix)
        {
            FluidSettings s = FluidSettings.Water();
            if (prefix == "Wcsph.") s.Method = PressureMethod.Wcsph;
            return s;
        }

        [TestCaseSource(nameof(Numbers))]
        public void EveryNumberRefusesWhatItsRangeExcludes(string prefix, NumberSetting row, Func<FluidSettings, object> block)
        {
            Interval range = row.Range;
            var refused = new List<float> { float.NaN, float.PositiveInfinity, float.NegativeInfinity, range.Lower - Math.Max(1e-3f, Math.Abs(range.Lower)) };
            if (range.LowerOpen) refused.Add(range.Lower);
            if (range.Bounded) refused.Add(range.Upper * 2 + 1);
            if (range.Bounded && range.UpperOpen) refused.Add(range.Upper);
            foreach (float x in refused)
            {
                FluidSettings s = Running(prefix);
                row.Value(block(s)) = x;
                SettingsProblem problem = s.Validate().Single(p => p.Parameter == prefix + row.Name);
                Assert.That(problem.ToString(), Does.StartWith($"{prefix}{row.Name} = ").And.Contain("must be a finite number"), $"{x}");
                Assert.That(problem.Allowed, Does.Contain(Setting.Format(range.Lower)));
            }
            if (!range.LowerOpen)
            {
                FluidSettings s = Running(prefix);
                row.Value(block(s)) = range.Lower;
                Assert.That(s.Validate().Select(p => p.Parameter), Has.No.Member(prefix + row.Name), "the closed lower end is allowed");
            }
        }

        [Test]
        public void IntegersAreBoundedByTheirLimitOrByAnotherSetting()
        {
            FluidSettings s = FluidSettings.Water();
            s.Dfsph.ChebyshevStart = 101;
            SettingsProblem problem = s.Validate().Single();
            Assert.That(problem.ToString(), Is.EqualTo("Dfsph.ChebyshevStart = 101: must be an integer in [0, MaxIterations = 100]"));
            s.Dfsph.MaxIterations = 1001;
            Assert.That(s.Validate().Select(p => p.ToString()), Has.Member("Dfsph.MaxIterations = 1001: must be an integer in [1, 1000]"));
        }

        [Test]
        public void ChoicesNameTheirValues()
        {
            var s = new FluidSettings { Method = (PressureMethod)7, Sort = (NeighbourSort)9 };
            Assert.That(s.Validate().Select(p => p.ToString()), Is.EquivalentTo(new[]
            {
                "Method = 7: must be Dfsph, Wcsph or Muller2003",
                "Sort = 9: must be Counting or Bitonic",
            }));
        }

        [Test]
        public void AMethodsBlockIsCheckedOnlyWhenItRuns()
        {
            FluidSettings s = FluidSettings.Water();
            s.Wcsph.SoundSpeed = 0;
            Assert.That(s.Validate(), Is.Empty);
            s.Method = PressureMethod.Wcsph;
            Assert.That(s.Validate().Single().ToString(), Is.EqualTo("Wcsph.SoundSpeed = 0: must be a finite number in [0.01, 10000] m/s"));
        }
    }
}
