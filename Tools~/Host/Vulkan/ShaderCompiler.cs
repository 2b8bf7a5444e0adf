using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Security.Cryptography;
using System.Text;
using System.Text.RegularExpressions;

namespace Rill.Sph.Host.Vulkan
{
    /// <summary>A kernel a .compute file declares with Unity's "#pragma kernel NAME [DEFINE[=VALUE] ...]".</summary>
    public readonly struct KernelDeclaration
    {
        public readonly string Name;
        public readonly string[] Defines;

        public KernelDeclaration(string name, string[] defines)
        {
            Name = name;
            Defines = defines;
        }
    }

    /// <summary>
    /// Compiles the HLSL kernels of Runtime/Shaders to SPIR-V with glslangValidator, one module per
    /// kernel, cached by a hash of the sources, the include files and the command line.
    /// </summary>
    public sealed class ShaderCompiler
    {
        static readonly Regex KernelPragma = new Regex(@"^\s*#pragma\s+kernel\s+(\w+)((?:\s+[\w=]+)*)\s*$", RegexOptions.Multiline);
        static readonly Regex Include = new Regex(@"^\s*#include\s+""([^""]+)""", RegexOptions.Multiline);

        public string ShaderDirectory { get; }
        public string CacheDirectory { get; }

        public ShaderCompiler(string shaderDirectory, string cacheDirectory)
        {
            ShaderDirectory = shaderDirectory;
            CacheDirectory = cacheDirectory;
        }

        /// <summary>Runtime/Shaders of the package this program runs from, or $RILL_SHADERS.</summary>
        public static string FindShaderDirectory()
        {
            string fromEnvironment = Environment.GetEnvironmentVariable("RILL_SHADERS");
            if (!string.IsNullOrEmpty(fromEnvironment)) return fromEnvironment;
            for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir != null; dir = dir.Parent)
            {
                string candidate = Path.Combine(dir.FullName, "Runtime", "Shaders");
                if (File.Exists(Path.Combine(dir.FullName, "package.json")) && Directory.Exists(candidate))
                    return candidate;
            }
            throw new DirectoryNotFoundException("Runtime/Shaders not found above " + AppContext.BaseDirectory + "; set RILL_SHADERS");
        }

        public static string DefaultCacheDirectory()
        {
            string root = Environment.GetEnvironmentVariable("XDG_CACHE_HOME");
            if (string.IsNullOrEmpty(root))
                root = Path.Combine(Environment.GetFolderPath(Environment.SpecialFolder.UserProfile), ".cache");
            return Path.Combine(root, "rill", "spirv");
        }

        /// <summary>Shaders are found by file name anywhere under ShaderDirectory, as Unity finds assets by name.</summary>
        public string PathOf(string shaderName)
        {
            string[] found = Directory.GetFiles(ShaderDirectory, shaderName + ".compute", SearchOption.AllDirectories);
            if (found.Length > 1)
                throw new InvalidOperationException($"compute shader '{shaderName}' is ambiguous: {string.Join(", ", found)}");
            return found.Length == 1 ? found[0] : Path.Combine(ShaderDirectory, shaderName + ".compute");
        }

        public static IReadOnlyList<KernelDeclaration> ParseKernels(string source)
            => KernelPragma.Matches(source)
                .Select(m => new KernelDeclaration(m.Groups[1].Value,
                    m.Groups[2].Value.Split((char[])null, StringSplitOptions.RemoveEmptyEntries)))
                .ToList();

        public IReadOnlyList<KernelDeclaration> Kernels(string shaderName)
        {
            string path = PathOf(shaderName);
            if (!File.Exists(path))
                throw new FileNotFoundException($"compute shader '{shaderName}' not found", path);
            return ParseKernels(File.ReadAllText(path));
        }

        /// <summary>SPIR-V of one kernel; compiled once per distinct source text.</summary>
        public byte[] Compile(string shaderName, KernelDeclaration kernel, string stage = "comp")
        {
            string path = PathOf(shaderName);
            var args = new List<string> { "-D", "-V", "-S", stage, "-e", kernel.Name, "--auto-map-bindings", "-I" + ShaderDirectory };
            args.AddRange(kernel.Defines.Select(d => "-D" + d));

            string key = Hash(GlslangVersion.Value + string.Join("\n", args) + "\n" + SourceWithIncludes(path, new[] { ShaderDirectory }, new HashSet<string>()));
            string cached = Path.Combine(CacheDirectory, $"{shaderName}.{kernel.Name}.{key}.spv");
            if (File.Exists(cached))
                return File.ReadAllBytes(cached);

            Directory.CreateDirectory(CacheDirectory);
            string output = cached + "." + Environment.ProcessId + ".tmp";
            args.Add("-o");
            args.Add(output);
            args.Add(path);
            Run("glslangValidator", args, $"{shaderName}.compute kernel {kernel.Name}");
            File.Move(output, cached, overwrite: true);
            return File.ReadAllBytes(cached);
        }

        /// <summary>
        /// SPIR-V of one stage of a drawing program (Tools~/Host/Graphics): HLSL text whose includes are
        /// looked up in includeDirectories, every resource in descriptor set `set`, so that the vertex and
        /// fragment stages, compiled apart, never claim the same binding.
        /// </summary>
        public byte[] CompileStage(string label, string source, string stage, string entryPoint, IReadOnlyList<string> includeDirectories, int set)
        {
            Directory.CreateDirectory(CacheDirectory);
            string sourceKey = Hash(source);
            string sourcePath = Path.Combine(CacheDirectory, $"{label}.{sourceKey}.hlsl");
            if (!File.Exists(sourcePath)) File.WriteAllText(sourcePath, source);

            var args = new List<string> { "-D", "-V", "-S", stage, "-e", entryPoint, "--auto-map-bindings", "--resource-set-binding", stage, set.ToString(), "-fhlsl_functionality1" };
            args.AddRange(includeDirectories.Select(d => "-I" + d));
            string key = Hash(GlslangVersion.Value + string.Join("\n", args) + "\n" + SourceWithIncludes(sourcePath, includeDirectories, new HashSet<string>()));
            string cached = Path.Combine(CacheDirectory, $"{label}.{entryPoint}.{key}.spv");
            if (File.Exists(cached))
                return File.ReadAllBytes(cached);

            string output = cached + "." + Environment.ProcessId + ".tmp";
            args.Add("-o");
            args.Add(output);
            args.Add(sourcePath);
            Run("glslangValidator", args, $"{label} {stage} stage {entryPoint}");
            File.Move(output, cached, overwrite: true);
            return File.ReadAllBytes(cached);
        }

        /// <summary>The text of a file followed by that of every file it includes, recursively.</summary>
        static string SourceWithIncludes(string path, IReadOnlyList<string> includeDirectories, HashSet<string> seen)
        {
            if (!seen.Add(Path.GetFullPath(path))) return "";
            string text = File.ReadAllText(path);
            var all = new StringBuilder(text);
            foreach (Match m in Include.Matches(text))
            {
                string included = new[] { Path.GetDirectoryName(path) }.Concat(includeDirectories)
                    .Select(d => Path.Combine(d, m.Groups[1].Value)).FirstOrDefault(File.Exists);
                if (included != null) all.Append('\n').Append(SourceWithIncludes(included, includeDirectories, seen));
            }
            return all.ToString();
        }

        static string Hash(string text)
            => Convert.ToHexString(SHA256.HashData(Encoding.UTF8.GetBytes(text))).Substring(0, 16).ToLowerInvariant();

        static readonly Lazy<string> GlslangVersion = new Lazy<string>(() => Run("glslangValidator", new[] { "--version" }, "--version"));

        static string Run(string program, IEnumerable<string> args, string what) => ExternalTool.Run(program, args, "glslang-tools", what);
    }
}
