using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using NUnit.Framework;
using Rill.Sph.Host.Graphics;
using Rill.Sph.Host.Vulkan;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// The host draws with the HLSL of the .shader files Unity imports, not a copy: every pass compiles
    /// from the file itself, and the only files that differ are the stand-ins for Unity's own includes.
    /// </summary>
    public class RenderShaderTests
    {
        static readonly string Shaders = Path.Combine(PackageRoot.Path, "Runtime", "Shaders");
        static readonly string StandIns = HostShader.StandInDirectory(Shaders);
        static readonly Regex Include = new Regex(@"^\s*#include\s+""([^""]+)""", RegexOptions.Multiline);
        // Unity's built-in shader values and macros, as UnityShaderVariables.cginc and UnityCG.cginc name them.
        static readonly Regex BuiltIn = new Regex(@"\b(UNITY_[A-Z0-9_]+|unity_\w+|glstate_\w+|_(?:ScreenParams|ProjectionParams|ZBufferParams|WorldSpaceCameraPos|Time))\b");

        public static IEnumerable<string> ShaderNames() =>
            Directory.GetFiles(Path.Combine(PackageRoot.Path, "Runtime", "Shaders"), "*.shader", SearchOption.AllDirectories)
                .Select(f => Path.GetRelativePath(Path.Combine(PackageRoot.Path, "Runtime", "Shaders"), f)[..^".shader".Length].Replace('\\', '/'))
                .OrderBy(n => n);

        static IEnumerable<string> HlslFiles() =>
            Directory.GetFiles(Shaders, "*.*", SearchOption.AllDirectories).Where(f => f.EndsWith(".shader") || f.EndsWith(".hlsl"));

        [TestCaseSource(nameof(ShaderNames))]
        public void EveryPassCompilesOnTheHostAndPassesSpirvValidation(string shader)
        {
            using var context = new GraphicsContext(Gpu.Device);
            using var compiled = new HostShader(context, shader);
            var includes = new[] { Path.GetDirectoryName(compiled.File.Path), Shaders, StandIns };
            foreach (ShaderLabFile.Pass pass in compiled.File.Passes)
                foreach (var (stage, entry, set) in new[] { ("vert", pass.Vertex, 0), ("frag", pass.Fragment, 1) })
                {
                    string spirv = Path.Combine(Path.GetTempPath(), $"rill-{Guid.NewGuid():N}.spv");
                    File.WriteAllBytes(spirv, Gpu.Device.Compiler.CompileStage(shader.Replace('/', '.'), pass.Source, stage, entry, includes, set));
                    var (exitCode, output) = PackageRoot.Run("spirv-val", spirv);
                    File.Delete(spirv);
                    Assert.That(exitCode, Is.EqualTo(0), $"{shader} pass '{pass.Name}' {stage} {entry}: {output}");
                }
        }

        [TestCaseSource(nameof(ShaderNames))]
        public void TheHostCompilesEachPassFromTheFilesOwnHlsl(string shader)
        {
            string text = File.ReadAllText(Path.Combine(Shaders, shader + ".shader"));
            var file = ShaderLabFile.Load(Path.Combine(Shaders, shader + ".shader"));
            Assert.That(file.Passes, Is.Not.Empty);
            foreach (ShaderLabFile.Pass pass in file.Passes)
            {
                foreach (Match include in Include.Matches(text))
                    Assert.That(pass.Source, Does.Contain(include.Value.Trim()), $"{shader} pass '{pass.Name}'");
                Assert.That(text, Does.Contain("#pragma vertex " + pass.Vertex).And.Contain("#pragma fragment " + pass.Fragment));
            }
        }

        [Test]
        public void EveryIncludeIsThePackagesOwnOrHasAHostStandIn()
        {
            foreach (string file in HlslFiles())
                foreach (Match include in Include.Matches(File.ReadAllText(file)))
                {
                    string name = include.Groups[1].Value;
                    bool own = File.Exists(Path.Combine(Path.GetDirectoryName(file), name)) || File.Exists(Path.Combine(Shaders, name));
                    bool standIn = File.Exists(Path.Combine(StandIns, name));
                    Assert.That(own ^ standIn, $"{Path.GetRelativePath(PackageRoot.Path, file)} includes \"{name}\": " +
                        (own ? "the package's own file also has a stand-in, so the host would not draw what Unity draws" : "neither the package nor Tools~/Host/Graphics/UnityStandIn has it"));
                }
        }

        [Test]
        public void EveryUnityBuiltInTheShadersUseIsStoodIn()
        {
            string standIns = string.Concat(Directory.GetFiles(StandIns).Select(File.ReadAllText));
            var declared = new HashSet<string>(BuiltIn.Matches(standIns).Select(m => m.Value));
            foreach (string file in HlslFiles())
            {
                var used = BuiltIn.Matches(File.ReadAllText(file)).Select(m => m.Value).Where(n => !n.EndsWith("_INCLUDED")).Distinct();
                Assert.That(used.Where(n => !declared.Contains(n)), Is.Empty, $"{Path.GetRelativePath(PackageRoot.Path, file)} uses Unity built-ins the host's stand-in lacks");
            }
        }
    }
}
