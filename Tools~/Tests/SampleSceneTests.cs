using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The sample scenes are written as text here, so they are held to what the editor writes: the
    /// four scene-settings objects every scene has, and a prefab instance where a sample shows a prefab,
    /// its overrides aimed at objects the prefab really has.
    /// </summary>
    public class SampleSceneTests
    {
        static readonly string Root = PackageRoot.Path;

        static string[] Scenes() => Directory.GetFiles(Path.Combine(Root, "Samples~"), "*.unity", SearchOption.AllDirectories)
            .Select(f => Path.GetRelativePath(Root, f)).OrderBy(f => f).ToArray();

        static string Guid(string asset) => Regex.Match(File.ReadAllText(Path.Combine(Root, asset + ".meta")), @"guid: (\w+)").Groups[1].Value;

        [Test]
        public void ThereAreSampleScenes() => Assert.That(Scenes(), Has.Length.GreaterThanOrEqualTo(2));

        [TestCaseSource(nameof(Scenes))]
        public void EverySceneOpensWithTheFourSettingsObjects(string scene)
        {
            var headers = Regex.Matches(File.ReadAllText(Path.Combine(Root, scene)), @"^--- !u!(\d+) &(\d+)\n(\w+):", RegexOptions.Multiline)
                .Take(4).Select(m => $"{m.Groups[1].Value} &{m.Groups[2].Value} {m.Groups[3].Value}");
            Assert.That(headers, Is.EqualTo(new[] { "29 &1 OcclusionCullingSettings", "104 &2 RenderSettings", "157 &3 LightmapSettings", "196 &4 NavMeshSettings" }));
        }

        [Test]
        public void TheDamBreakSceneIsAnInstanceOfItsPrefab()
        {
            string scene = File.ReadAllText(Path.Combine(Root, "Samples~/DamBreak/Dam Break.unity"));
            string prefab = Guid("Samples~/DamBreak/Dam Break.prefab");
            Assert.That(scene, Does.Contain($"m_SourcePrefab: {{fileID: 100100000, guid: {prefab}, type: 3}}"));
            Assert.That(scene, Does.Not.Contain($"guid: {Guid("Runtime/FluidSimulator.cs")}"), "a copy of the prefab's simulator in the scene");
        }

        [TestCaseSource(nameof(Scenes))]
        public void EveryPrefabOverrideTargetsAnObjectOfThePrefab(string scene)
        {
            var prefabs = Directory.GetFiles(Path.Combine(Root, "Samples~"), "*.prefab", SearchOption.AllDirectories)
                .Concat(Directory.GetFiles(Path.Combine(Root, "Runtime"), "*.prefab", SearchOption.AllDirectories))
                .ToDictionary(p => Guid(Path.GetRelativePath(Root, p)), p => File.ReadAllText(p));
            foreach (Match target in Regex.Matches(File.ReadAllText(Path.Combine(Root, scene)), @"- target: \{fileID: (\d+), guid: (\w+), type: 3\}"))
            {
                Assert.That(prefabs.TryGetValue(target.Groups[2].Value, out string yaml), Is.True, $"{scene}: guid {target.Groups[2].Value} is not a prefab of the package");
                Assert.That(yaml, Does.Contain($" &{target.Groups[1].Value}\n"), $"{scene}: the prefab has no object {target.Groups[1].Value}");
            }
        }
    }
}
