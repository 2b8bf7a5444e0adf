using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;

namespace Rill.Sph.Host.Graphics
{
    /// <summary>
    /// The passes of a Unity .shader file as the host draws them: each pass's HLSL (the HLSLINCLUDE blocks
    /// then its HLSLPROGRAM, exactly as Unity compiles them), its entry points and the few render states
    /// the package's shaders set. Only what Rill's shaders use is understood; anything else is an error,
    /// so a new state in a .shader cannot be silently ignored here.
    /// </summary>
    public sealed class ShaderLabFile
    {
        public sealed class Pass
        {
            public string Name = "";
            public string LightMode = "";
            public string Source = "";
            public string Vertex = "", Fragment = "";
            public bool ZWrite = true;
            public string ZTest = "LEqual";
            public string Cull = "Back";
            /// <summary>Blend factors (source, destination), or null for no blending.</summary>
            public (string source, string destination)? Blend;
            public bool ColorMaskOff;
        }

        static readonly Regex Block = new Regex(@"\b(HLSLINCLUDE|HLSLPROGRAM)\b(.*?)\bENDHLSL\b", RegexOptions.Singleline);
        static readonly Regex PassStart = new Regex(@"\bPass\s*\{");
        static readonly Regex Pragma = new Regex(@"^\s*#pragma\s+(vertex|fragment)\s+(\w+)", RegexOptions.Multiline);
        static readonly Regex Comment = new Regex(@"//[^\n]*");

        public string Path { get; }
        public string Name { get; }
        public IReadOnlyList<Pass> Passes { get; }

        ShaderLabFile(string path, string name, List<Pass> passes)
        {
            Path = path;
            Name = name;
            Passes = passes;
        }

        public Pass this[string passName] => Passes.FirstOrDefault(p => p.Name == passName)
            ?? throw new ArgumentException($"{System.IO.Path.GetFileName(Path)} has no pass '{passName}' (it has {string.Join(", ", Passes.Select(p => $"'{p.Name}'"))})");

        public static ShaderLabFile Load(string path)
        {
            string text = File.ReadAllText(path);
            var programs = new List<string>();
            string includes = "";
            // HLSL blocks first, so that nothing inside them is read as ShaderLab.
            string shaderLab = Block.Replace(text, m =>
            {
                if (m.Groups[1].Value == "HLSLINCLUDE")
                {
                    includes += m.Groups[2].Value;
                    return "";
                }
                programs.Add(m.Groups[2].Value);
                return $" @PROGRAM{programs.Count - 1} ";
            });
            shaderLab = Comment.Replace(shaderLab, "");
            string name = Regex.Match(shaderLab, @"Shader\s+""([^""]+)""").Groups[1].Value;

            var passes = new List<Pass>();
            foreach (Match start in PassStart.Matches(shaderLab))
            {
                string body = Braced(shaderLab, start.Index + start.Length - 1);
                var pass = new Pass();
                Match program = Regex.Match(body, @"@PROGRAM(\d+)");
                if (!program.Success) throw new FormatException($"{path}: a pass without HLSLPROGRAM");
                string hlsl = programs[int.Parse(program.Groups[1].Value)];
                pass.Source = includes + "\n" + hlsl;
                foreach (Match p in Pragma.Matches(hlsl))
                    if (p.Groups[1].Value == "vertex") pass.Vertex = p.Groups[2].Value; else pass.Fragment = p.Groups[2].Value;
                ReadStates(path, Regex.Replace(body, @"@PROGRAM\d+", ""), pass);
                passes.Add(pass);
            }
            if (passes.Count == 0) throw new FormatException($"{path}: no Pass found");
            return new ShaderLabFile(path, name, passes);
        }

        static void ReadStates(string path, string body, Pass pass)
        {
            Match tags = Regex.Match(body, @"Tags\s*\{([^}]*)\}");
            Match lightMode = Regex.Match(tags.Groups[1].Value, @"""LightMode""\s*=\s*""(\w+)""");
            if (lightMode.Success) pass.LightMode = lightMode.Groups[1].Value;
            body = Regex.Replace(body, @"Tags\s*\{[^}]*\}", "");
            foreach (string line in body.Split('\n').Select(l => l.Trim()).Where(l => l.Length > 0))
            {
                string[] words = line.Split((char[])null, StringSplitOptions.RemoveEmptyEntries);
                switch (words[0])
                {
                    case "Name": pass.Name = line.Substring(4).Trim().Trim('"'); break;
                    case "ZWrite": pass.ZWrite = words[1] == "On"; break;
                    case "ZTest": pass.ZTest = words[1]; break;
                    case "Cull": pass.Cull = words[1]; break;
                    case "Blend": pass.Blend = words[1] == "Off" ? null : (words[1], words[2]); break;
                    case "ColorMask": pass.ColorMaskOff = words[1] == "0"; break;
                    case "}": break;
                    default: throw new FormatException($"{path}: the host does not know the pass state '{line}'");
                }
            }
        }

        /// <summary>The text between the brace at `open` and its partner.</summary>
        static string Braced(string text, int open)
        {
            int depth = 0;
            for (int i = open; i < text.Length; i++)
            {
                if (text[i] == '{') depth++;
                else if (text[i] == '}' && --depth == 0) return text.Substring(open + 1, i - open - 1);
            }
            throw new FormatException("unbalanced braces in a .shader file");
        }
    }
}
