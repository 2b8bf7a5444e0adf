using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Rill.Sph.Host.Vulkan;
using Silk.NET.Vulkan;

namespace Rill.Sph.Host.Graphics
{
    /// <summary>
    /// A Unity .shader file of Runtime/Shaders compiled for the host: each pass's HLSL through
    /// glslangValidator, with UnityStandIn/ in place of Unity's include files. Vertex resources live in
    /// descriptor set 0 and fragment ones in set 1.
    /// </summary>
    public sealed unsafe class HostShader : IDisposable
    {
        internal sealed class Stage
        {
            public ShaderModule Module;
            public SpirvReflection Reflection;
            public string Entry;
        }

        internal sealed class CompiledPass
        {
            public ShaderLabFile.Pass Source;
            public Stage Vertex, Fragment;
            public DescriptorSetLayout[] SetLayouts;
            public PipelineLayout Layout;
            public readonly Dictionary<string, Pipeline> Pipelines = new Dictionary<string, Pipeline>();
        }

        readonly GraphicsContext context;
        internal readonly List<CompiledPass> Passes = new List<CompiledPass>();
        public ShaderLabFile File { get; }

        /// <summary>Where the host's stand-ins for Unity's include files are.</summary>
        public static string StandInDirectory(string shaderDirectory) =>
            Path.GetFullPath(Path.Combine(shaderDirectory, "..", "..", "Tools~", "Host", "Graphics", "UnityStandIn"));

        /// <param name="name">the .shader file's path below Runtime/Shaders without the extension, or a full path</param>
        public HostShader(GraphicsContext context, string name)
        {
            this.context = context;
            ShaderCompiler compiler = context.Device.Compiler;
            string path = Path.IsPathRooted(name) ? name : Path.Combine(compiler.ShaderDirectory, name + ".shader");
            name = Path.IsPathRooted(name) ? Path.GetFileNameWithoutExtension(name) : name;
            if (!System.IO.File.Exists(path)) throw new FileNotFoundException($"shader '{name}' not found", path);
            File = ShaderLabFile.Load(path);
            var includes = new[] { Path.GetDirectoryName(path), compiler.ShaderDirectory, StandInDirectory(compiler.ShaderDirectory) };
            string label = name.Replace('/', '.');
            foreach (ShaderLabFile.Pass pass in File.Passes)
            {
                var compiled = new CompiledPass { Source = pass };
                compiled.Vertex = CreateStage(compiler.CompileStage(label, pass.Source, "vert", pass.Vertex, includes, 0), pass.Vertex);
                compiled.Fragment = CreateStage(compiler.CompileStage(label, pass.Source, "frag", pass.Fragment, includes, 1), pass.Fragment);
                compiled.SetLayouts = new[]
                {
                    SetLayout(compiled.Vertex.Reflection, ShaderStageFlags.VertexBit),
                    SetLayout(compiled.Fragment.Reflection, ShaderStageFlags.FragmentBit),
                };
                fixed (DescriptorSetLayout* layouts = compiled.SetLayouts)
                {
                    var info = new PipelineLayoutCreateInfo { SType = StructureType.PipelineLayoutCreateInfo, SetLayoutCount = 2, PSetLayouts = layouts };
                    VulkanComputeDevice.Check(context.Vk.CreatePipelineLayout(context.Device.Device, &info, null, out compiled.Layout), "vkCreatePipelineLayout");
                }
                Passes.Add(compiled);
            }
        }

        /// <summary>The index of the pass with this Name (Unity's Material.FindPass).</summary>
        public int FindPass(string passName)
        {
            int index = Passes.FindIndex(p => p.Source.Name == passName);
            if (index < 0) throw new ArgumentException($"{File.Name} has no pass '{passName}' (it has {string.Join(", ", Passes.Select(p => $"'{p.Source.Name}'"))})");
            return index;
        }

        Stage CreateStage(byte[] spirv, string entry)
        {
            var stage = new Stage { Reflection = SpirvReflection.Parse(spirv), Entry = entry };
            if (stage.Reflection.Bindings.Any(b => b.IsSampler))
                throw new InvalidOperationException($"{File.Name}: the host has no samplers; read textures with Load");
            fixed (byte* code = spirv)
            {
                var info = new ShaderModuleCreateInfo { SType = StructureType.ShaderModuleCreateInfo, CodeSize = (nuint)spirv.Length, PCode = (uint*)code };
                VulkanComputeDevice.Check(context.Vk.CreateShaderModule(context.Device.Device, &info, null, out stage.Module), "vkCreateShaderModule");
            }
            return stage;
        }

        DescriptorSetLayout SetLayout(SpirvReflection reflection, ShaderStageFlags stage)
        {
            var bindings = reflection.Bindings;
            var layoutBindings = stackalloc DescriptorSetLayoutBinding[Math.Max(bindings.Count, 1)];
            for (int b = 0; b < bindings.Count; b++)
                layoutBindings[b] = new DescriptorSetLayoutBinding
                {
                    Binding = (uint)bindings[b].Binding,
                    DescriptorType = GraphicsContext.TypeOf(bindings[b]),
                    DescriptorCount = 1,
                    StageFlags = stage,
                };
            var info = new DescriptorSetLayoutCreateInfo { SType = StructureType.DescriptorSetLayoutCreateInfo, BindingCount = (uint)bindings.Count, PBindings = layoutBindings };
            VulkanComputeDevice.Check(context.Vk.CreateDescriptorSetLayout(context.Device.Device, &info, null, out DescriptorSetLayout layout), "vkCreateDescriptorSetLayout");
            return layout;
        }

        public void Dispose()
        {
            Vk vk = context.Vk;
            Device device = context.Device.Device;
            vk.DeviceWaitIdle(device);
            foreach (CompiledPass pass in Passes)
            {
                foreach (Pipeline pipeline in pass.Pipelines.Values) vk.DestroyPipeline(device, pipeline, null);
                vk.DestroyPipelineLayout(device, pass.Layout, null);
                foreach (DescriptorSetLayout layout in pass.SetLayouts) vk.DestroyDescriptorSetLayout(device, layout, null);
                vk.DestroyShaderModule(device, pass.Vertex.Module, null);
                vk.DestroyShaderModule(device, pass.Fragment.Module, null);
            }
        }
    }
}
