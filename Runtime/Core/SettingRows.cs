using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Numerics;

namespace Rill.Sph.Core
{
    /// <summary>A float in an interval, finite.</summary>
    public sealed class NumberSetting : Setting
    {
        readonly FieldRef<object, float> field;

        internal NumberSetting(string name, FieldRef<object, float> field, Interval range, string doc, string unit, string note, string rule)
            : base(name, doc, rule)
        {
            this.field = field;
            Range = range;
            Unit = unit;
            Note = note;
        }

        public Interval Range { get; }

        /// <summary>SI unit ("m", "s", "Pa s"), or null for a pure number.</summary>
        public string Unit { get; }

        /// <summary>What a special value means ("0: off"), or null.</summary>
        public string Note { get; }

        public ref float Value(object block) => ref field(block);

        /// <summary>"a finite number > 0", "a finite number in (0, 0.1] s", "a finite number in [0, 1) (0: off)".</summary>
        public string Message => (Range.Bounded ? $"a finite number in {Range}{(Unit != null ? " " + Unit : "")}" : $"a finite number {Range}")
                                 + (Note != null ? $" ({Note})" : "");

        public override string Allowed => $"{Range}{(Range.Bounded && Unit != null ? " " + Unit : "")}{(Note != null ? $" ({Note})" : "")}";

        public override void Check(object block, string parameter, List<SettingsProblem> problems)
        {
            float x = field(block);
            if (!Range.Contains(x)) problems.Add(new SettingsProblem(parameter, x, Message));
        }

        public override bool Same(object a, object b) => field(a) == field(b);
        public override void Copy(object from, object to) => field(to) = field(from);
        public override object Echo(object block) => field(block);
    }

    /// <summary>An int from Min up to a bound that is fixed or another integer setting of the block.</summary>
    public sealed class IntegerSetting : Setting
    {
        readonly FieldRef<object, int> field;
        readonly Func<object, int> max;

        internal IntegerSetting(string name, FieldRef<object, int> field, int min, Func<object, int> max, string maxSetting, string doc)
            : base(name, doc, null)
        {
            this.field = field;
            this.max = max;
            Min = min;
            MaxSetting = maxSetting;
        }

        public int Min { get; }

        /// <summary>The setting whose value bounds this one (MaxIterations), or null for a fixed bound.</summary>
        public string MaxSetting { get; }

        /// <summary>The upper bound in this block.</summary>
        public int Max(object block) => max(block);

        public ref int Value(object block) => ref field(block);

        public override string Allowed => MaxSetting != null
            ? $"[{Min}, {char.ToLowerInvariant(MaxSetting[0]) + MaxSetting.Substring(1)}]"
            : $"[{Min}, {max(null)}]";

        public override void Check(object block, string parameter, List<SettingsProblem> problems)
        {
            int x = field(block), upper = max(block);
            if (x < Min || x > upper)
                problems.Add(new SettingsProblem(parameter, x.ToString(CultureInfo.InvariantCulture),
                    MaxSetting != null ? $"an integer in [{Min}, {MaxSetting} = {upper}]" : $"an integer in [{Min}, {upper}]"));
        }

        public override bool Same(object a, object b) => field(a) == field(b);
        public override void Copy(object from, object to) => field(to) = field(from);
        public override object Echo(object block) => field(block);
    }

    /// <summary>A switch.</summary>
    public sealed class FlagSetting : Setting
    {
        readonly FieldRef<object, bool> field;

        internal FlagSetting(string name, FieldRef<object, bool> field, string doc) : base(name, doc, null) => this.field = field;

        public ref bool Value(object block) => ref field(block);

        public override string Allowed => "true, false";
        public override void Check(object block, string parameter, List<SettingsProblem> problems) { }
        public override bool Same(object a, object b) => field(a) == field(b);
        public override void Copy(object from, object to) => field(to) = field(from);
        public override object Echo(object block) => field(block);
    }

    /// <summary>Three finite floats; a problem names the axis (Gravity.y).</summary>
    public sealed class VectorSetting : Setting
    {
        readonly FieldRef<object, Vector3> field;

        internal VectorSetting(string name, FieldRef<object, Vector3> field, string doc) : base(name, doc, null) => this.field = field;

        public ref Vector3 Value(object block) => ref field(block);

        public override string Allowed => "finite";

        public override void Check(object block, string parameter, List<SettingsProblem> problems)
        {
            Vector3 v = field(block);
            for (int axis = 0; axis < 3; axis++)
            {
                float x = axis == 0 ? v.X : axis == 1 ? v.Y : v.Z;
                if (float.IsNaN(x) || float.IsInfinity(x))
                    problems.Add(new SettingsProblem($"{parameter}.{"xyz"[axis]}", x, "a finite number"));
            }
        }

        public override bool Same(object a, object b) => field(a) == field(b);
        public override void Copy(object from, object to) => field(to) = field(from);

        public override object Echo(object block)
        {
            Vector3 v = field(block);
            return new[] { v.X, v.Y, v.Z };
        }
    }

    /// <summary>One of an enum's names; a scene file writes it in lower case.</summary>
    public sealed class ChoiceSetting : Setting
    {
        readonly Func<object, int> get;
        readonly Action<object, int> set;
        readonly int[] values;

        internal ChoiceSetting(string name, Type type, Func<object, int> get, Action<object, int> set, string doc) : base(name, doc, null)
        {
            this.get = get;
            this.set = set;
            Type = type;
            Names = Enum.GetNames(type);
            values = Enum.GetValues(type).Cast<object>().Select(Convert.ToInt32).ToArray();
        }

        public Type Type { get; }

        /// <summary>The enum's names in the order of their values.</summary>
        public IReadOnlyList<string> Names { get; }

        public int Get(object block) => get(block);
        public void Set(object block, int value) => set(block, value);

        /// <summary>The value named, in any case, or null.</summary>
        public int? Parse(string name)
        {
            for (int i = 0; i < Names.Count; i++)
                if (string.Equals(Names[i], name, StringComparison.OrdinalIgnoreCase)) return values[i];
            return null;
        }

        /// <summary>"a, b or c".</summary>
        public static string OneOf(IReadOnlyList<string> names) =>
            names.Count == 1 ? names[0] : string.Join(", ", names.Take(names.Count - 1)) + " or " + names[names.Count - 1];

        public override string Allowed => string.Join(", ", Names.Select(n => n.ToLowerInvariant()));

        public override void Check(object block, string parameter, List<SettingsProblem> problems)
        {
            int x = get(block);
            if (Array.IndexOf(values, x) < 0)
                problems.Add(new SettingsProblem(parameter, Enum.ToObject(Type, x).ToString(), OneOf(Names)));
        }

        public override bool Same(object a, object b) => get(a) == get(b);
        public override void Copy(object from, object to) => set(to, get(from));
        public override object Echo(object block) => Enum.ToObject(Type, get(block)).ToString().ToLowerInvariant();
    }

    /// <summary>A method's own block of settings (FluidSettings.Dfsph), checked only when that method runs.</summary>
    public sealed class BlockSetting : Setting
    {
        readonly Func<object, object> get;
        readonly Action<object, object> set;

        internal BlockSetting(string name, Func<object, object> get, Action<object, object> set, SettingsTable table, string doc) : base(name, doc, null)
        {
            this.get = get;
            this.set = set;
            Table = table;
        }

        public SettingsTable Table { get; }

        /// <summary>The block, made with its defaults where the field is null.</summary>
        public object Get(object block)
        {
            object inner = get(block);
            if (inner == null) set(block, inner = Table.Create());
            return inner;
        }

        object OrDefaults(object block) => get(block) ?? Table.Create();

        public override string Allowed => "an object";

        public override void Check(object block, string parameter, List<SettingsProblem> problems) =>
            Table.Validate(OrDefaults(block), parameter + ".", null, problems);

        public override bool Same(object a, object b) => Table.Same(OrDefaults(a), OrDefaults(b));

        public override void Copy(object from, object to)
        {
            object copy = Table.Create();
            Table.Copy(OrDefaults(from), copy);
            set(to, copy);
        }

        public override object Echo(object block) => Table.Echo(OrDefaults(block), null);
    }
}
