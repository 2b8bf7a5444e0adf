using System;
using System.Collections.Generic;
using System.Linq;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// Runs every dispatch on Vulkan and, where the kernel has a CPU port, on the CPU device too, from the same
    /// input: before each dispatch the buffers the kernel has bound are copied from Vulkan to their CPU twins,
    /// after it both sides are read back and compared word by word. The solver itself sees Vulkan's results, so
    /// each kernel is compared on the inputs a real run gives it, and a difference is the kernel's own.
    /// </summary>
    sealed class LockstepDevice : IComputeDevice
    {
        readonly IComputeDevice gpu, cpu;
        /// <summary>Per "Shader.Kernel": dispatches compared and the largest difference of any output word.</summary>
        public readonly Dictionary<string, KernelDifference> Differences = new Dictionary<string, KernelDifference>();
        /// <summary>Kernels dispatched that the CPU device has no port of.</summary>
        public readonly SortedSet<string> Unported = new SortedSet<string>();
        /// <summary>
        /// The buffers whose words follow the order of atomics: a particle's arrival rank in its cell
        /// (CountingSort.compute). They are compared as sets of (cell, rank) pairs, which any order of arrival
        /// leaves the same; the sorted order after them is compared word by word.
        /// </summary>
        static readonly HashSet<string> ArrivalOrder = new HashSet<string> { "CountingSort.CountCells.ArrivalRanks", "CountingSort.CountCellsDraining.ArrivalRanks" };

        public LockstepDevice(IComputeDevice gpu, IComputeDevice cpu)
        {
            this.gpu = gpu;
            this.cpu = cpu;
        }

        public string Name => $"{gpu.Name} in lockstep with {cpu.Name}";

        public IComputeShader LoadShader(string name) => new Shader(this, name, gpu.LoadShader(name), TryLoad(name));

        IComputeShader TryLoad(string name)
        {
            try { return cpu.LoadShader(name); }
            catch (ArgumentException) { return null; }
        }

        public IComputeBuffer CreateBuffer(ComputeBufferKind kind, int count, int stride)
            => new Pair(gpu.CreateBuffer(kind, count, stride), cpu.CreateBuffer(kind, count, stride));

        public void Dispose() { }

        public sealed class KernelDifference
        {
            public int Dispatches;
            public double Largest;
            public string Where = "";
        }

        public sealed class Pair : IComputeBuffer
        {
            public readonly IComputeBuffer Gpu, Cpu;
            public Pair(IComputeBuffer gpu, IComputeBuffer cpu) { Gpu = gpu; Cpu = cpu; }
            public int Count => Gpu.Count;
            public int Stride => Gpu.Stride;
            public void SetData<T>(T[] data) where T : unmanaged { Gpu.SetData(data); Cpu.SetData(data); }
            public void GetData<T>(T[] data) where T : unmanaged => Gpu.GetData(data);
            public void GetData<T>(T[] data, int first) where T : unmanaged => Gpu.GetData(data, first);
            public IComputeReadback RequestRead(int count, int first) => Gpu.RequestRead(count, first);
            public void Dispose() { Gpu.Dispose(); Cpu.Dispose(); }

            public uint[] Words(bool fromGpu)
            {
                var words = new uint[Count * Stride / 4];
                (fromGpu ? Gpu : Cpu).GetData(words);
                return words;
            }
        }

        sealed class Shader : IComputeShader
        {
            readonly LockstepDevice owner;
            readonly IComputeShader gpu, cpu;
            readonly Dictionary<int, Dictionary<string, Pair>> buffers = new Dictionary<int, Dictionary<string, Pair>>();
            readonly Dictionary<string, Pair> constants = new Dictionary<string, Pair>();
            readonly Dictionary<int, int> cpuKernels = new Dictionary<int, int>();
            readonly Dictionary<int, string> names = new Dictionary<int, string>();

            public Shader(LockstepDevice owner, string name, IComputeShader gpu, IComputeShader cpu)
            {
                this.owner = owner;
                Name = name;
                this.gpu = gpu;
                this.cpu = cpu;
            }

            public string Name { get; }

            public int FindKernel(string name)
            {
                int kernel = gpu.FindKernel(name);
                names[kernel] = $"{Name}.{name}";
                try
                {
                    if (cpu != null) cpuKernels[kernel] = cpu.FindKernel(name);
                }
                catch (ArgumentException) { }
                return kernel;
            }

            public int GetThreadGroupSizeX(int kernel) => gpu.GetThreadGroupSizeX(kernel);

            public void SetBuffer(int kernel, string name, IComputeBuffer buffer)
            {
                var pair = (Pair)buffer;
                gpu.SetBuffer(kernel, name, pair.Gpu);
                if (cpuKernels.TryGetValue(kernel, out int k)) cpu.SetBuffer(k, name, pair.Cpu);
                if (!buffers.TryGetValue(kernel, out var bound)) buffers[kernel] = bound = new Dictionary<string, Pair>();
                bound[name] = pair;
            }

            public void SetConstantBuffer(string name, IComputeBuffer buffer)
            {
                var pair = (Pair)buffer;
                gpu.SetConstantBuffer(name, pair.Gpu);
                cpu?.SetConstantBuffer(name, pair.Cpu);
                constants[name] = pair;
            }

            public void SetInt(string name, int value)
            {
                gpu.SetInt(name, value);
                cpu?.SetInt(name, value);
            }

            public void Dispatch(int kernel, int groupsX, int groupsY, int groupsZ)
                => Run(kernel, null, () => gpu.Dispatch(kernel, groupsX, groupsY, groupsZ), k => cpu.Dispatch(k, groupsX, groupsY, groupsZ));

            public void DispatchIndirect(int kernel, IComputeBuffer arguments, int byteOffset)
            {
                var pair = (Pair)arguments;
                Run(kernel, pair, () => gpu.DispatchIndirect(kernel, pair.Gpu, byteOffset), k => cpu.DispatchIndirect(k, pair.Cpu, byteOffset));
            }

            void Run(int kernel, Pair arguments, Action onGpu, Action<int> onCpu)
            {
                string name = names[kernel];
                if (!cpuKernels.TryGetValue(kernel, out int cpuKernel))
                {
                    owner.Unported.Add(name);
                    onGpu();
                    return;
                }
                var bound = buffers.TryGetValue(kernel, out var b) ? b : new Dictionary<string, Pair>();
                var inputs = bound.Values.Concat(constants.Values).Distinct().ToList();
                if (arguments != null && !inputs.Contains(arguments)) inputs.Add(arguments);
                foreach (Pair pair in inputs)
                    pair.Cpu.SetData(pair.Words(fromGpu: true));
                onGpu();
                onCpu(cpuKernel);
                if (!owner.Differences.TryGetValue(name, out KernelDifference difference))
                    owner.Differences[name] = difference = new KernelDifference();
                difference.Dispatches++;
                foreach (var (buffer, pair) in bound)
                {
                    uint[] g = pair.Words(fromGpu: true), c = pair.Words(fromGpu: false);
                    int at = 0;
                    double d = ArrivalOrder.Contains($"{name}.{buffer}") ? SameRanksPerCell(bound["SortKeys"], g, c) : Compare(g, c, out at);
                    if (d > difference.Largest)
                    {
                        difference.Largest = d;
                        difference.Where = $"{buffer}[{at}]: {BitConverter.UInt32BitsToSingle(g[at]):R} on Vulkan, {BitConverter.UInt32BitsToSingle(c[at]):R} on the CPU";
                    }
                }
            }
        }

        /// <summary>
        /// The largest difference between two copies of a buffer, word by word: 0 where the bits agree; otherwise
        /// |a - b| / max(|a|, |b|, the buffer's largest magnitude) of the words read as floats, so that a velocity
        /// component near zero is held to the scene's speeds, not to itself. Integers (denormal as floats) that
        /// differ come out as large differences, as does a NaN or an infinity on either side.
        /// </summary>
        public static double Compare(uint[] a, uint[] b, out int worst)
        {
            worst = 0;
            double scale = 0;
            for (int i = 0; i < a.Length; i++)
                scale = Math.Max(scale, Math.Max(Magnitude(a[i]), Magnitude(b[i])));
            double largest = 0;
            for (int i = 0; i < a.Length; i++)
            {
                if (a[i] == b[i]) continue;
                float x = BitConverter.UInt32BitsToSingle(a[i]), y = BitConverter.UInt32BitsToSingle(b[i]);
                if (!float.IsFinite(x) || !float.IsFinite(y))
                {
                    worst = i;
                    return double.PositiveInfinity;
                }
                double d = Math.Abs((double)x - y) / Math.Max(Math.Max(Math.Abs(x), Math.Abs(y)), scale);
                if (d > largest)
                {
                    largest = d;
                    worst = i;
                }
            }
            return largest;
        }

        /// <summary>0 if both devices gave each cell the same ranks (the cell's arrival order may differ), else 1.</summary>
        static double SameRanksPerCell(Pair sortKeys, uint[] gpuRanks, uint[] cpuRanks)
        {
            uint[] g = sortKeys.Words(fromGpu: true), c = sortKeys.Words(fromGpu: false);
            var a = g.Zip(gpuRanks, (k, r) => ((ulong)k << 32) | r).OrderBy(p => p);
            var b = c.Zip(cpuRanks, (k, r) => ((ulong)k << 32) | r).OrderBy(p => p);
            return a.SequenceEqual(b) ? 0 : 1;
        }

        static double Magnitude(uint word)
        {
            float x = BitConverter.UInt32BitsToSingle(word);
            return float.IsFinite(x) ? Math.Abs(x) : 0;
        }
    }
}
