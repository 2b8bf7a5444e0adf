using System;
using System.Collections;
using System.Collections.Generic;

namespace Rill.Sph.Core
{
    /// <summary>
    /// The settings of one block declared once, one row per field, in the order of the fields: validation, equality
    /// and copies follow from it here; the scene reader, report.json, the Unity asset's inspector and the scene-format
    /// table of the docs follow from it too, and the tests check the asset's fields and the preset assets against it
    /// (Documentation~/scene-format.md, "settings"). SPlisHSPlasH's createNumericParameter does the same for its GUI
    /// and JSON; this one is written for Rill's blocks.
    /// </summary>
    public sealed class SettingsTable : IEnumerable<Setting>
    {
        readonly List<Setting> rows = new List<Setting>();
        readonly Func<object> create;

        /// <param name="create">a block with its defaults</param>
        public SettingsTable(Func<object> create) => this.create = create;

        public void Add(Setting row)
        {
            if (Find(row.Key) != null) throw new ArgumentException($"{row.Name} is declared twice");
            rows.Add(row);
        }

        public IReadOnlyList<Setting> Rows => rows;

        /// <summary>A block with every default.</summary>
        public object Create() => create();

        /// <summary>The row of a key, or null.</summary>
        public Setting Find(string key)
        {
            foreach (Setting row in rows)
                if (row.Key == key) return row;
            return null;
        }

        /// <summary>
        /// Every row's problems, named prefix + Name. A method's block (a BlockSetting read by one method) is checked only
        /// when that method runs; null checks every block.
        /// </summary>
        public void Validate(object block, string prefix, PressureMethod? method, List<SettingsProblem> problems)
        {
            foreach (Setting row in rows)
                if (Reads(row, method))
                    row.Check(block, prefix + row.Name, problems);
        }

        /// <summary>Every row equal; allocates nothing, so a simulator may compare its settings each frame.</summary>
        public bool Same(object a, object b)
        {
            for (int i = 0; i < rows.Count; i++)
                if (!rows[i].Same(a, b)) return false;
            return true;
        }

        /// <summary>Every row's value from one block into another; the method blocks are copied, not shared.</summary>
        public void Copy(object from, object to)
        {
            foreach (Setting row in rows)
                row.Copy(from, to);
        }

        /// <summary>Each key and its value as a scene file writes it; a method's block that method does not run is null.</summary>
        public Dictionary<string, object> Echo(object block, PressureMethod? method)
        {
            var echo = new Dictionary<string, object>();
            foreach (Setting row in rows)
                echo[row.Key] = Reads(row, method) ? row.Echo(block) : null;
            return echo;
        }

        static bool Reads(Setting row, PressureMethod? method) =>
            !(row is BlockSetting) || method == null || row.ReadBy == null || row.ReadBy == method;

        public IEnumerator<Setting> GetEnumerator() => rows.GetEnumerator();
        IEnumerator IEnumerable.GetEnumerator() => GetEnumerator();
    }
}
