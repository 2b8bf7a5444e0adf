using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.InteropServices;
using NUnit.Framework;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// FluidSettingsAsset, compiled against the Unity stubs, read back by reflection-only loading and its IL: one
    /// serialized field per row of FluidSettings.Table, named by the row's key, of the row's type, the method blocks
    /// as the core's own classes; ToSettings writes every field of FluidSettings from every field of the asset,
    /// ApplyPreset the reverse, and Matches compares them all. No Unity runs here: this is what can be checked of it.
    /// </summary>
    public class FluidSettingsAssetTests
    {
        const string Asset = "Rill.Sph.FluidSettingsAsset";
        static string Assembly => Path.Combine(PackageRoot.Path, ".build", "bin", "Rill.Sph", "release", "Rill.Sph.dll");

        static string TypeOf(Setting row) => row switch
        {
            NumberSetting _ => "System.Single",
            IntegerSetting _ => "System.Int32",
            FlagSetting _ => "System.Boolean",
            VectorSetting _ => "UnityEngine.Vector3",
            ChoiceSetting c => c.Type.FullName,
            BlockSetting b => b.Table.Create().GetType().FullName,
            _ => throw new AssertionException($"{row.GetType().Name}: teach this test the asset's type for it"),
        };

        [Test]
        public void TheAssetHasOneFieldPerRowOfTheTable()
        {
            var paths = Directory.GetFiles(Path.GetDirectoryName(Assembly), "*.dll").Concat(Directory.GetFiles(RuntimeEnvironment.GetRuntimeDirectory(), "*.dll"))
                .GroupBy(Path.GetFileName).Select(g => g.First());
            using var context = new MetadataLoadContext(new PathAssemblyResolver(paths));
            Type asset = context.LoadFromAssemblyPath(Assembly).GetType(Asset, true);
            var fields = asset.GetFields(BindingFlags.Public | BindingFlags.Instance).Select(f => $"{f.Name}: {f.FieldType.FullName}").ToList();
            var rows = FluidSettings.Table.Rows.Select(r => $"{r.Key}: {TypeOf(r)}").ToList();
            Assert.That(fields, Is.EqualTo(rows),
                $"rows the asset lacks: {string.Join(", ", rows.Except(fields))}; fields no row declares: {string.Join(", ", fields.Except(rows))} (or the order differs)");
        }

        /// <summary>FluidSimulator calls Matches each frame; the core comparisons it makes allocate nothing once warm.</summary>
        [Test]
        public void ComparingSettingsAllocatesNothing()
        {
            FluidSettings a = FluidSettings.Water(), b = FluidSettings.Water();
            bool same = a.SameAs(b) && a.Dfsph.SameAs(b.Dfsph) && a.Wcsph.SameAs(b.Wcsph);
            long before = GC.GetAllocatedBytesForCurrentThread();
            for (int i = 0; i < 100; i++)
                same &= a.SameAs(b) && a.Dfsph.SameAs(b.Dfsph) && a.Wcsph.SameAs(b.Wcsph);
            Assert.That(GC.GetAllocatedBytesForCurrentThread() - before, Is.Zero, "bytes allocated by 100 comparisons");
            Assert.That(same, Is.True);
        }

        static IEnumerable<string> Core(string op) => FluidSettings.Table.Rows.Select(r => $"{op} Rill.Sph.Core.FluidSettings::{r.Name}");
        static IEnumerable<string> Own(string op) => FluidSettings.Table.Rows.Select(r => $"{op} {Asset}::{r.Key}");

        [TestCase("ToSettings", "st", "ld")]
        [TestCase("ApplyPreset", "ld", "st")]
        [TestCase("Matches", "ld", "ld")]
        public void ConversionsUseEveryRow(string method, string core, string own)
        {
            using var il = new IlAllocations(Assembly);
            HashSet<string> used = il.FieldsUsedBy(Asset, method);
            Assert.That(Core(core).Concat(Own(own)).Where(f => !used.Contains(f)), Is.Empty, $"{method} misses these fields");
        }
    }
}
