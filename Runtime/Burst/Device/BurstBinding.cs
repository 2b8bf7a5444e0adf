using System;
using System.Collections.Concurrent;
using System.Collections.Generic;
using System.Reflection;
using System.Runtime.InteropServices;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;

namespace Rill.Sph
{
    /// <summary>
    /// Fills a kernel's job from what the shader had bound when it was dispatched, as Unity binds a kernel's
    /// resources by the names the compiled kernel declares: a NativeArray field takes the buffer bound under its
    /// name, a field of a constant-buffer struct (FluidConstants, DfsphConstants...) the constant buffer named
    /// like its type, an int or uint field the loose constant of its name (0 when none was set, as in Unity).
    /// A buffer the kernel declares and nobody bound is an error naming both, as in Unity.
    /// </summary>
    static class BurstBinding
    {
        enum Role { Buffer, Constants, Loose }

        static readonly ConcurrentDictionary<Type, (FieldInfo field, Role role, MethodInfo view)[]> layouts =
            new ConcurrentDictionary<Type, (FieldInfo, Role, MethodInfo)[]>();
        static readonly MethodInfo reinterpret = typeof(NativeArray<byte>).GetMethod(nameof(NativeArray<byte>.Reinterpret));

        public static int SizeOf(Type type) => Marshal.SizeOf(type);

        public static object Fill(string shader, BurstKernel kernel, IReadOnlyDictionary<string, BurstComputeBuffer> buffers,
            IReadOnlyDictionary<string, BurstComputeBuffer> constants, IReadOnlyDictionary<string, int> loose)
        {
            object job = Activator.CreateInstance(kernel.Job);
            foreach (var (field, role, view) in Layout(kernel.Job))
            {
                switch (role)
                {
                    case Role.Buffer:
                        if (!buffers.TryGetValue(field.Name, out BurstComputeBuffer buffer))
                            throw new InvalidOperationException($"{shader}.{kernel.Name}: buffer {field.Name} is not set (SetBuffer binds per kernel)");
                        Type element = field.FieldType.GetGenericArguments()[0];
                        if (buffer.Stride != SizeOf(element))
                            throw new InvalidOperationException($"{shader}.{kernel.Name}: buffer {field.Name} has stride {buffer.Stride} but the kernel reads elements of {SizeOf(element)} bytes ({element.Name})");
                        field.SetValue(job, view.Invoke(buffer.Bytes, new object[] { 1 }));
                        break;
                    case Role.Constants:
                        if (!constants.TryGetValue(field.FieldType.Name, out BurstComputeBuffer cbuffer))
                            throw new InvalidOperationException($"{shader}.{kernel.Name}: constant buffer {field.FieldType.Name} is not set");
                        field.SetValue(job, Read(cbuffer.Bytes, field.FieldType, $"{shader}.{kernel.Name}"));
                        break;
                    default:
                        loose.TryGetValue(field.Name, out int value);
                        field.SetValue(job, field.FieldType == typeof(uint) ? (object)unchecked((uint)value) : value);
                        break;
                }
            }
            return job;
        }

        static unsafe object Read(NativeArray<byte> bytes, Type type, string kernel)
        {
            if (bytes.Length < SizeOf(type))
                throw new InvalidOperationException($"{kernel}: constant buffer {type.Name} holds {bytes.Length} bytes, the struct {SizeOf(type)}");
            return Marshal.PtrToStructure((IntPtr)NativeArrayUnsafeUtility.GetUnsafeReadOnlyPtr(bytes), type);
        }

        static (FieldInfo, Role, MethodInfo)[] Layout(Type job) => layouts.GetOrAdd(job, t =>
        {
            var fields = new List<(FieldInfo, Role, MethodInfo)>();
            foreach (FieldInfo field in t.GetFields(BindingFlags.Instance | BindingFlags.Public))
            {
                Type type = field.FieldType;
                if (type.IsGenericType && type.GetGenericTypeDefinition() == typeof(NativeArray<>))
                    fields.Add((field, Role.Buffer, reinterpret.MakeGenericMethod(type.GetGenericArguments()[0])));
                else if (type == typeof(int) || type == typeof(uint))
                    fields.Add((field, Role.Loose, null));
                else
                    fields.Add((field, Role.Constants, null));
            }
            return fields.ToArray();
        });
    }
}
