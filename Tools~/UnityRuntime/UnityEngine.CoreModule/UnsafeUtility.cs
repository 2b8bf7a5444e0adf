// https://docs.unity3d.com/2022.3/Documentation/ScriptReference/Unity.Collections.LowLevel.Unsafe.UnsafeUtility.html
// The members the CPU device uses to write a dispatch's constants into its copy of a job.
using System;
using System.Reflection;
using System.Runtime.InteropServices;
using RuntimeUnsafe = System.Runtime.CompilerServices.Unsafe;

namespace Unity.Collections.LowLevel.Unsafe
{
    public static unsafe class UnsafeUtility
    {
        static readonly MethodInfo offsetIn = typeof(UnsafeUtility).GetMethod(nameof(OffsetIn), BindingFlags.NonPublic | BindingFlags.Static);

        /// <summary>The address of a struct, valid while it stays where it is (a local, or pinned memory).</summary>
        public static void* AddressOf<T>(ref T output) where T : struct => RuntimeUnsafe.AsPointer(ref output);

        public static void MemCpy(void* destination, void* source, long size) => Buffer.MemoryCopy(source, destination, size, size);

        /// <summary>
        /// The field's offset in its struct. The stand-in's NativeArray holds references, so a job struct has the
        /// runtime's automatic layout, which nothing reports: the offset is where a copy whose field alone is set
        /// differs from a zeroed one. Unmanaged fields only (those the CPU device writes by address).
        /// </summary>
        public static int GetFieldOffset(FieldInfo field)
        {
            if (!field.DeclaringType.IsValueType || !IsUnmanaged(field.FieldType))
                throw new NotSupportedException($"the stand-in finds the offsets of unmanaged fields of structs only, not {field.DeclaringType.Name}.{field.Name}");
            return (int)offsetIn.MakeGenericMethod(field.DeclaringType).Invoke(null, new object[] { field });
        }

        static int OffsetIn<T>(FieldInfo field) where T : struct
        {
            object marker = Activator.CreateInstance(field.FieldType);
            GCHandle pin = GCHandle.Alloc(marker, GCHandleType.Pinned);
            try
            {
                int size = Marshal.SizeOf(field.FieldType);
                for (int i = 0; i < size; i++)
                    ((byte*)pin.AddrOfPinnedObject())[i] = 0xFF;
            }
            finally
            {
                pin.Free();
            }
            T probe = default;
            field.SetValueDirect(__makeref(probe), marker);
            byte* bytes = (byte*)RuntimeUnsafe.AsPointer(ref probe);
            for (int i = 0; i < RuntimeUnsafe.SizeOf<T>(); i++)
                if (bytes[i] != 0)
                    return i;
            throw new InvalidOperationException($"{typeof(T).Name}.{field.Name} changed no byte of its struct");
        }

        static bool IsUnmanaged(Type type)
        {
            if (type.IsPrimitive || type.IsEnum) return true;
            if (!type.IsValueType) return false;
            foreach (FieldInfo field in type.GetFields(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic))
                if (!IsUnmanaged(field.FieldType))
                    return false;
            return true;
        }
    }
}
