using System;
using System.Collections.Generic;
using Rill.Sph.Core;

namespace Rill.Sph
{
    /// <summary>
    /// One .compute file on the CPU: its kernels' jobs, and what is bound to them. As in Unity, buffers bind per
    /// kernel, constant buffers and loose constants per shader, and each dispatch sees the loose constants as they
    /// were when it was dispatched.
    /// </summary>
    sealed class BurstComputeShader : IComputeShader
    {
        readonly BurstComputeDevice device;
        readonly BurstKernel[] kernels;
        readonly BurstBinding[] bindings;
        readonly Dictionary<string, BurstComputeBuffer>[] buffers;
        readonly Dictionary<string, BurstComputeBuffer> constants = new Dictionary<string, BurstComputeBuffer>();
        readonly Dictionary<string, int> loose = new Dictionary<string, int>();
        readonly uint[] indirectGroups = new uint[3];

        public BurstComputeShader(BurstComputeDevice device, string name, BurstKernel[] kernels)
        {
            this.device = device;
            Name = name;
            this.kernels = kernels;
            bindings = new BurstBinding[kernels.Length];
            buffers = new Dictionary<string, BurstComputeBuffer>[kernels.Length];
            for (int k = 0; k < kernels.Length; k++)
            {
                bindings[k] = kernels[k].Bind();
                buffers[k] = new Dictionary<string, BurstComputeBuffer>();
            }
        }

        public string Name { get; }

        public int FindKernel(string name)
        {
            for (int k = 0; k < kernels.Length; k++)
                if (kernels[k].Name == name)
                    return k;
            throw new ArgumentException($"{Name}.compute: the CPU device has no port of kernel {name} (BurstKernels)", nameof(name));
        }

        public int GetThreadGroupSizeX(int kernel) => Kernel(kernel).ThreadGroupSizeX;

        public void SetBuffer(int kernel, string name, IComputeBuffer buffer)
        {
            Kernel(kernel);
            buffers[kernel][name] = Own(buffer, name);
        }

        public void SetConstantBuffer(string name, IComputeBuffer buffer) => constants[name] = Own(buffer, name);

        public void SetInt(string name, int value) => loose[name] = value;

        public void Dispatch(int kernel, int groupsX, int groupsY, int groupsZ)
        {
            BurstKernel port = Kernel(kernel);
            if (groupsX < 0 || groupsY < 0 || groupsZ < 0)
                throw new ArgumentOutOfRangeException(nameof(groupsX), $"{Name}.{port.Name}: thread groups ({groupsX}, {groupsY}, {groupsZ}) must not be negative");
            if (groupsX == 0 || groupsY == 0 || groupsZ == 0)
                return;
            // A kernel run per group sees groups (x, y) as Execute(x + ThreadGroupsX y); one run per thread, one row.
            if (groupsZ != 1 || (groupsY != 1 && !port.PerGroup))
                throw new NotSupportedException($"{Name}.{port.Name}: its CPU port runs {(port.PerGroup ? "a plane" : "one row")} of thread groups, not ({groupsX}, {groupsY}, {groupsZ})");
            int executions = port.Executions(checked(groupsX * groupsY));
            device.Enqueue(bindings[kernel].Schedule(Name, port, buffers[kernel], constants, loose, groupsX, executions, device.Queue));
        }

        public void DispatchIndirect(int kernel, IComputeBuffer arguments, int byteOffset)
        {
            if (byteOffset < 0 || byteOffset % 4 != 0 || byteOffset + 12 > (long)arguments.Count * arguments.Stride)
                throw new ArgumentOutOfRangeException(nameof(byteOffset), byteOffset, $"three uints inside a buffer of {arguments.Count} x {arguments.Stride} bytes");
            if (arguments.Stride != 4)
                throw new ArgumentException($"indirect arguments of stride {arguments.Stride}: the CPU device reads them as uints (stride 4)", nameof(arguments));
            // Completes the queue: the groups are what the kernels before it wrote.
            arguments.GetData(indirectGroups, byteOffset / 4);
            Dispatch(kernel, checked((int)indirectGroups[0]), checked((int)indirectGroups[1]), checked((int)indirectGroups[2]));
        }

        BurstKernel Kernel(int kernel)
        {
            if (kernel < 0 || kernel >= kernels.Length)
                throw new ArgumentOutOfRangeException(nameof(kernel), kernel, $"{Name} has kernels 0 to {kernels.Length - 1}");
            return kernels[kernel];
        }

        BurstComputeBuffer Own(IComputeBuffer buffer, string name)
            => buffer as BurstComputeBuffer ?? throw new ArgumentException($"{Name}: {name} is a {buffer?.GetType().Name ?? "null"}, not a buffer of the CPU device", nameof(buffer));
    }
}
