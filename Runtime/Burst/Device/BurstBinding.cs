using System;
using System.Collections.Generic;
using System.Reflection;
using System.Runtime.InteropServices;
using Unity.Collections;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Jobs;

namespace Rill.Sph
{
    /// <summary>
    /// One kernel's job as one shader binds it, as Unity binds a kernel's resources by the names the compiled kernel
    /// declares: a NativeArray field takes the buffer bound under its name, a field of a constant-buffer struct
    /// (FluidConstants, DfsphConstants...) the constant buffer named like its type, an int or uint field the loose
    /// constant of its name (0 when none was set, as in Unity), ThreadGroupsX the dispatch's groups in x.
    /// A buffer the kernel declares and nobody bound is an error naming both, as in Unity.
    /// </summary>
    abstract class BurstBinding
    {
        public static int SizeOf(Type type) => Marshal.SizeOf(type);

        /// <summary>Schedules the kernel over count indices after the job before it, with what is bound now.</summary>
        public abstract JobHandle Schedule(string shader, BurstKernel kernel, IReadOnlyDictionary<string, BurstComputeBuffer> buffers,
            IReadOnlyDictionary<string, BurstComputeBuffer> constants, IReadOnlyDictionary<string, int> loose, int groupsX, int count, JobHandle after);
    }

    /// <summary>
    /// The job's buffers are written into a bound copy when a binding changes (by reflection: rare); each dispatch copies
    /// it and writes its constants at their offsets, so that a dispatch allocates nothing.
    /// </summary>
    sealed unsafe class BurstBinding<T> : BurstBinding where T : struct, IJobParallelFor
    {
        enum Role { Buffer, Constants, Loose, GroupsX }

        struct Field
        {
            public FieldInfo Info;
            /// <summary>What the field binds by: the buffer's or loose constant's name, or the constant buffer's (its type's).</summary>
            public string Name;
            public Role Role;
            public int Offset, Size;
            public MethodInfo View;
        }

        static readonly Field[] fields = Layout();

        readonly Func<T, T> setup;
        readonly int batch;
        readonly BurstComputeBuffer[] viewed = new BurstComputeBuffer[fields.Length];
        T bound;

        public BurstBinding(Func<T, T> setup, int batch)
        {
            this.setup = setup;
            this.batch = batch;
        }

        public override JobHandle Schedule(string shader, BurstKernel kernel, IReadOnlyDictionary<string, BurstComputeBuffer> buffers,
            IReadOnlyDictionary<string, BurstComputeBuffer> constants, IReadOnlyDictionary<string, int> loose, int groupsX, int count, JobHandle after)
        {
            Bind(shader, kernel, buffers);
            T job = bound;
            byte* at = (byte*)UnsafeUtility.AddressOf(ref job);
            foreach (Field field in fields)
            {
                switch (field.Role)
                {
                    case Role.Constants:
                        if (!constants.TryGetValue(field.Name, out BurstComputeBuffer cbuffer))
                            throw new InvalidOperationException($"{shader}.{kernel.Name}: constant buffer {field.Name} is not set");
                        NativeArray<byte> bytes = cbuffer.Bytes;
                        if (bytes.Length < field.Size)
                            throw new InvalidOperationException($"{shader}.{kernel.Name}: constant buffer {field.Name} holds {bytes.Length} bytes, the struct {field.Size}");
                        UnsafeUtility.MemCpy(at + field.Offset, NativeArrayUnsafeUtility.GetUnsafeReadOnlyPtr(bytes), field.Size);
                        break;
                    case Role.Loose:
                        loose.TryGetValue(field.Name, out int value);
                        *(int*)(at + field.Offset) = value;
                        break;
                    case Role.GroupsX:
                        *(int*)(at + field.Offset) = groupsX;
                        break;
                }
            }
            if (setup != null) job = setup(job);
            return job.Schedule(count, batch, after);
        }

        // The bound copy's views follow the buffers bound now; a disposed buffer throws here, naming itself.
        void Bind(string shader, BurstKernel kernel, IReadOnlyDictionary<string, BurstComputeBuffer> buffers)
        {
            object rebound = null;
            for (int f = 0; f < fields.Length; f++)
            {
                Field field = fields[f];
                if (field.Role != Role.Buffer) continue;
                if (!buffers.TryGetValue(field.Name, out BurstComputeBuffer buffer))
                    throw new InvalidOperationException($"{shader}.{kernel.Name}: buffer {field.Name} is not set (SetBuffer binds per kernel)");
                NativeArray<byte> bytes = buffer.Bytes;
                if (buffer == viewed[f]) continue;
                if (buffer.Stride != field.Size)
                    throw new InvalidOperationException($"{shader}.{kernel.Name}: buffer {field.Name} has stride {buffer.Stride} but the kernel reads elements of {field.Size} bytes ({field.Info.FieldType.GetGenericArguments()[0].Name})");
                rebound ??= bound;
                field.Info.SetValue(rebound, field.View.Invoke(bytes, new object[] { 1 }));
                viewed[f] = buffer;
            }
            if (rebound != null) bound = (T)rebound;
        }

        static Field[] Layout()
        {
            var layout = new List<Field>();
            MethodInfo reinterpret = typeof(NativeArray<byte>).GetMethod(nameof(NativeArray<byte>.Reinterpret));
            foreach (FieldInfo info in typeof(T).GetFields(BindingFlags.Instance | BindingFlags.Public))
            {
                Type type = info.FieldType;
                if (type.IsGenericType && type.GetGenericTypeDefinition() == typeof(NativeArray<>))
                {
                    Type element = type.GetGenericArguments()[0];
                    layout.Add(new Field { Info = info, Name = info.Name, Role = Role.Buffer, Size = SizeOf(element), View = reinterpret.MakeGenericMethod(element) });
                    continue;
                }
                Role role = type == typeof(int) || type == typeof(uint) ? (info.Name == "ThreadGroupsX" ? Role.GroupsX : Role.Loose) : Role.Constants;
                layout.Add(new Field { Info = info, Name = role == Role.Constants ? type.Name : info.Name, Role = role, Offset = UnsafeUtility.GetFieldOffset(info), Size = SizeOf(type) });
            }
            return layout.ToArray();
        }
    }
}
