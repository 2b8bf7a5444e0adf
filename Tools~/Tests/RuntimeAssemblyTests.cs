using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using NUnit.Framework;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// Runtime holds what a game runs (issue 19): every type of the runtime assemblies is reached (TypeReach) from
    /// where Unity enters them, the Unity layer's types that derive from Unity's own (MonoBehaviours,
    /// ScriptableObjects, render features) and the editor's code. What only tests or the host use lives elsewhere:
    /// the double-precision references in Tests/Reference (asmdef Rill.Sph.Tests.Reference), the host's rigid
    /// bodies in Tools~/Host/Bodies. Read from the assemblies Tools~/UnityCheck builds against the Unity stubs.
    /// </summary>
    public class RuntimeAssemblyTests
    {
        static readonly string Root = PackageRoot.Path;

        // Build folders under .build/bin: the runtime's assemblies, the Unity layer entered from Unity's types (the
        // URP feature once per URP line it compiles for), and the editor's, all of whose types are entered.
        static readonly string[] RuntimeAssemblies = { "Rill.Sph.Core", "Rill.Sph" };
        static readonly string[] EnteredByUnity = { "Rill.Sph", "Rill.Sph.Universal", "Rill.Sph.Universal17", "Rill.Sph.Universal17.3", "Rill.Sph.Universal17.3.Compatibility" };
        const string EditorAssembly = "Rill.Sph.Editor";

        // Left in the runtime though no game code names them, each with why (none now: Core's DrawArgs, which MirrorTests
        // holds to Frame.compute's, is what the CPU port of WriteDrawArguments writes).
        static readonly string[] Unnamed = { };

        static string Dll(string folder, string assembly) => Path.Combine(Root, ".build", "bin", folder, "release", assembly + ".dll");

        [Test]
        public void EveryTypeOfTheRuntimeIsReachedFromWhereUnityEntersIt()
        {
            var folders = EnteredByUnity.Append(EditorAssembly).Prepend("Rill.Sph.Core").Distinct().ToList();
            var paths = folders.Select(f => Dll(f, f.StartsWith("Rill.Sph.Universal") ? "Rill.Sph.Universal" : f)).ToList();
            foreach (string path in paths)
                Assert.That(File.Exists(path), path + " is missing: build Tools~/UnityCheck first (./rill test does)");
            using var reach = new TypeReach(paths);
            var roots = new List<(string, string)>();
            foreach (string assembly in new[] { "Rill.Sph", "Rill.Sph.Universal" })
                roots.AddRange(reach.DerivedFromOutside(assembly, scope => scope.StartsWith("Unity")).Select(t => (assembly, t)));
            roots.AddRange(reach.TypesOf(EditorAssembly).Select(t => (EditorAssembly, t)));
            Assert.That(roots, Does.Contain(("Rill.Sph", "Rill.Sph.FluidSimulator")), "the simulator component is where a game enters");

            HashSet<(string, string)> reached = reach.From(roots);
            var unreached = RuntimeAssemblies.SelectMany(a => reach.TypesOf(a).Where(t => !reached.Contains((a, t))).Select(t => $"{a}: {t}")).ToList();
            Assert.That(Unnamed.Except(unreached), Is.Empty, "no longer unnamed: take it off the list");
            unreached = unreached.Except(Unnamed).ToList();
            Assert.That(reached.Count(r => r.Item1 == "Rill.Sph.Core"), Is.GreaterThan(50), "the solver and what it schedules");
            Assert.That(unreached, Is.Empty, "types of the runtime assemblies that nothing a game runs names: tests' and tools' code belongs in Tests/ or Tools~/");
        }

        [Test]
        public void TheTestAssembliesCompileOnlyWhereTheTestsRun()
        {
            // UNITY_INCLUDE_TESTS: only in a project that lists the package under "testables", never in a player.
            var asmdefs = Directory.GetFiles(Path.Combine(Root, "Tests"), "*.asmdef", SearchOption.AllDirectories);
            Assert.That(asmdefs.Select(Path.GetFileName), Does.Contain("Rill.Sph.Tests.Reference.asmdef"));
            foreach (string file in asmdefs)
            {
                using JsonDocument asmdef = JsonDocument.Parse(File.ReadAllText(file));
                JsonElement root = asmdef.RootElement;
                Assert.That(root.GetProperty("defineConstraints").EnumerateArray().Select(c => c.GetString()), Does.Contain("UNITY_INCLUDE_TESTS"), file);
                Assert.That(root.GetProperty("autoReferenced").GetBoolean(), Is.False, file + ": a game's scripts must not see it");
            }
        }
    }
}
