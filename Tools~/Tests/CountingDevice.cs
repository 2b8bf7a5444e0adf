using System.Collections.Generic;
using Rill.Sph.Core;

namespace Rill.Sph.Tests.Host
{
    /// <summary>
    /// Passes everything to the device and counts dispatches per shader.kernel: what a scene pays for. The kernels named
    /// in Dropped are counted and not run, a broken device for checks that must catch one.
    /// </summary>
    sealed class CountingDevice : IComputeDevice
    {
        readonly IComputeDevice device;
        public readonly Dictionary<string, int> Dispatches = new Dictionary<string, int>();
        public readonly HashSet<string> Dropped = new HashSet<string>();

        public CountingDevice(IComputeDevice device) => this.device = device;

        public string Name => device.Name;

        public IComputeShader LoadShader(string name) => new CountingShader(device.LoadShader(name), Dispatches, Dropped);

        public IComputeBuffer CreateBuffer(ComputeBufferKind kind, int count, int stride) => device.CreateBuffer(kind, count, stride);

        // The shared device outlives this view of it.
        public void Dispose() { }
    }

    sealed class CountingShader : IComputeShader
    {
        readonly IComputeShader shader;
        readonly Dictionary<string, int> dispatches;
        readonly HashSet<string> dropped;
        readonly Dictionary<int, string> names = new Dictionary<int, string>();

        public CountingShader(IComputeShader shader, Dictionary<string, int> dispatches, HashSet<string> dropped)
        {
            this.shader = shader;
            this.dispatches = dispatches;
            this.dropped = dropped;
        }

        public string Name => shader.Name;

        public int FindKernel(string name)
        {
            int kernel = shader.FindKernel(name);
            names[kernel] = $"{Name}.{name}";
            return kernel;
        }

        public int GetThreadGroupSizeX(int kernel) => shader.GetThreadGroupSizeX(kernel);
        public void SetBuffer(int kernel, string name, IComputeBuffer buffer) => shader.SetBuffer(kernel, name, buffer);
        public void SetConstantBuffer(string name, IComputeBuffer buffer) => shader.SetConstantBuffer(name, buffer);
        public void SetInt(string name, int value) => shader.SetInt(name, value);

        public void Dispatch(int kernel, int groupsX, int groupsY, int groupsZ)
        {
            if (Count(kernel)) shader.Dispatch(kernel, groupsX, groupsY, groupsZ);
        }

        public void DispatchIndirect(int kernel, IComputeBuffer arguments, int byteOffset)
        {
            if (Count(kernel)) shader.DispatchIndirect(kernel, arguments, byteOffset);
        }

        // Whether the dispatch runs.
        bool Count(int kernel)
        {
            dispatches.TryGetValue(names[kernel], out int n);
            dispatches[names[kernel]] = n + 1;
            return !dropped.Contains(names[kernel]);
        }
    }
}
