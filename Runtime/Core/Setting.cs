using System;
using System.Collections.Generic;
using System.Globalization;

namespace Rill.Sph.Core
{
    /// <summary>A settings block's field by reference: a row reads and writes it without reflection or boxing.</summary>
    public delegate ref TValue FieldRef<TBlock, TValue>(TBlock block);

    /// <summary>
    /// One row of a SettingsTable: a public field of a settings block, with its key (the scene file's and the Unity
    /// asset's name), what it accepts, its doc and which method reads it. Its default is the field's initialiser.
    /// Blocks are classes, so a row takes them as object without boxing.
    /// </summary>
    public abstract class Setting
    {
        protected Setting(string name, string doc, string rule)
        {
            Name = name;
            Key = char.ToLowerInvariant(name[0]) + name.Substring(1);
            Doc = doc;
            Rule = rule;
        }

        /// <summary>The C# field, and the parameter its problems name (after the block's prefix).</summary>
        public string Name { get; }

        /// <summary>The field's name in a scene file, in report.json and on FluidSettingsAsset: Name in camelCase.</summary>
        public string Key { get; }

        /// <summary>What it does, for people: the inspector's tooltip and the scene format's "meaning".</summary>
        public string Doc { get; }

        /// <summary>A condition FluidSettings.Validate checks against other settings, in the scene format's words; or null.</summary>
        public string Rule { get; }

        /// <summary>The only method that reads it, or null for every method.</summary>
        public PressureMethod? ReadBy { get; private set; }

        /// <summary>This row, read by one method only.</summary>
        public Setting Of(PressureMethod method)
        {
            ReadBy = method;
            return this;
        }

        /// <summary>Adds a problem naming parameter, the value and what is allowed if the block's value is refused.</summary>
        public abstract void Check(object block, string parameter, List<SettingsProblem> problems);

        public abstract bool Same(object a, object b);

        public abstract void Copy(object from, object to);

        /// <summary>What is accepted, in the scene format's words.</summary>
        public abstract string Allowed { get; }

        /// <summary>The value as a scene file writes it: a float, int, bool, string, float[3], or a block's keys and values.</summary>
        public abstract object Echo(object block);

        /// <summary>A float as messages and docs write it: the shortest text that reads back the same (1e-06, 0.1).</summary>
        public static string Format(float x) => x.ToString("R", CultureInfo.InvariantCulture).Replace("E", "e");

        public static NumberSetting Number<T>(string name, FieldRef<T, float> field, Interval range, string doc, string unit = null, string note = null, string rule = null)
            => new NumberSetting(name, block => ref field((T)block), range, doc, unit, note, rule);

        public static IntegerSetting Integer<T>(string name, FieldRef<T, int> field, int min, int max, string doc)
            => new IntegerSetting(name, block => ref field((T)block), min, block => max, null, doc);

        /// <summary>An integer from min up to another integer setting of the same block.</summary>
        public static IntegerSetting Integer<T>(string name, FieldRef<T, int> field, int min, Func<T, int> max, string maxName, string doc)
            => new IntegerSetting(name, block => ref field((T)block), min, block => max((T)block), maxName, doc);

        public static FlagSetting Flag<T>(string name, FieldRef<T, bool> field, string doc)
            => new FlagSetting(name, block => ref field((T)block), doc);

        public static VectorSetting Vector<T>(string name, FieldRef<T, System.Numerics.Vector3> field, string doc)
            => new VectorSetting(name, block => ref field((T)block), doc);

        public static ChoiceSetting Choice<T, TEnum>(string name, Func<T, int> get, Action<T, int> set, string doc) where TEnum : Enum
            => new ChoiceSetting(name, typeof(TEnum), block => get((T)block), (block, value) => set((T)block, value), doc);

        public static BlockSetting Block<T, TBlock>(string name, Func<T, TBlock> get, Action<T, TBlock> set, SettingsTable table, string doc) where TBlock : class
            => new BlockSetting(name, block => get((T)block), (block, value) => set((T)block, (TBlock)value), table, doc);
    }

    /// <summary>Where a number may lie: each end open or closed; no upper end is +infinity. NaN and infinities never lie in one.</summary>
    public readonly struct Interval
    {
        public readonly float Lower, Upper;
        public readonly bool LowerOpen, UpperOpen;

        Interval(float lower, bool lowerOpen, float upper, bool upperOpen)
        {
            Lower = lower;
            LowerOpen = lowerOpen;
            Upper = upper;
            UpperOpen = upperOpen;
        }

        public static Interval Above(float lower) => new Interval(lower, true, float.PositiveInfinity, true);
        public static Interval AtLeast(float lower) => new Interval(lower, false, float.PositiveInfinity, true);
        public static Interval Closed(float lower, float upper) => new Interval(lower, false, upper, false);
        public static Interval OpenClosed(float lower, float upper) => new Interval(lower, true, upper, false);
        public static Interval ClosedOpen(float lower, float upper) => new Interval(lower, false, upper, true);

        public bool Bounded => !float.IsPositiveInfinity(Upper);

        public bool Contains(float x) =>
            !float.IsNaN(x) && !float.IsInfinity(x) && (LowerOpen ? x > Lower : x >= Lower) && (!Bounded || (UpperOpen ? x < Upper : x <= Upper));

        /// <summary>"> 0", ">= 0", "(0, 0.1]".</summary>
        public override string ToString() => Bounded
            ? $"{(LowerOpen ? "(" : "[")}{Setting.Format(Lower)}, {Setting.Format(Upper)}{(UpperOpen ? ")" : "]")}"
            : $"{(LowerOpen ? ">" : ">=")} {Setting.Format(Lower)}";
    }
}
