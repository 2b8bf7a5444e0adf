using System;
using System.Collections.Generic;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using Silk.NET.Core;
using Silk.NET.Core.Native;
using Silk.NET.Vulkan;

namespace Rill.Sph.Host.Vulkan
{
    /// <summary>
    /// The Khronos validation layer (Debian: vulkan-validationlayers) for a VulkanComputeDevice, with
    /// synchronization validation and optionally GPU-assisted validation, and every warning and
    /// error it reports collected in Messages. Lavapipe runs dispatches in order and hides a missing
    /// barrier; synchronization validation reports the hazard as a GPU would race on it.
    /// RILL_VALIDATION=sync or =gpu turns it on for any command; a test passes its own instance.
    /// </summary>
    public sealed unsafe class VulkanValidation
    {
        const string Layer = "VK_LAYER_KHRONOS_validation";
        const string DebugUtils = "VK_EXT_debug_utils";
        const string Features = "VK_EXT_validation_features";

        readonly List<string> messages = new List<string>();
        readonly bool echo;
        readonly ValidationFeatureEnableEXT[] enabled;
        GCHandle self;
        DebugUtilsMessengerEXT messenger;
        IntPtr layerName, debugUtilsName, featuresName, names, extensions, features, messengerInfo;

        /// <param name="gpuAssisted">Also GPU-assisted validation: out-of-bounds buffer access, checked by instrumented shaders.</param>
        /// <param name="echo">Also writes each message to stderr as it comes, for commands that do not read Messages.</param>
        public VulkanValidation(bool gpuAssisted = false, bool echo = false)
        {
            GpuAssisted = gpuAssisted;
            this.echo = echo;
            enabled = gpuAssisted
                ? new[] { ValidationFeatureEnableEXT.SynchronizationValidationExt, ValidationFeatureEnableEXT.GpuAssistedExt, ValidationFeatureEnableEXT.GpuAssistedReserveBindingSlotExt }
                : new[] { ValidationFeatureEnableEXT.SynchronizationValidationExt };
        }

        public bool GpuAssisted { get; }

        /// <summary>Every warning and error the layer reported, oldest first.</summary>
        public IReadOnlyList<string> Messages
        {
            get
            {
                lock (messages)
                    return messages.ToArray();
            }
        }

        /// <summary>null unless RILL_VALIDATION is "sync" or "gpu".</summary>
        public static VulkanValidation FromEnvironment()
        {
            string mode = Environment.GetEnvironmentVariable("RILL_VALIDATION");
            switch (mode)
            {
                case null:
                case "":
                    return null;
                case "sync":
                    return new VulkanValidation(echo: true);
                case "gpu":
                    return new VulkanValidation(gpuAssisted: true, echo: true);
                default:
                    throw new ArgumentException($"RILL_VALIDATION is '{mode}': it must be 'sync' (core and synchronization validation) or 'gpu' (also GPU-assisted)");
            }
        }

        /// <summary>Adds the layer, its extensions, its features and a messenger for vkCreateInstance itself.</summary>
        internal void Prepare(Vk vk, InstanceCreateInfo* info)
        {
            if (!HasLayer(vk))
                throw new InvalidOperationException($"{Layer} is not installed: apt-get install vulkan-validationlayers");
            layerName = Marshal.StringToHGlobalAnsi(Layer);
            debugUtilsName = Marshal.StringToHGlobalAnsi(DebugUtils);
            featuresName = Marshal.StringToHGlobalAnsi(Features);
            names = Marshal.AllocHGlobal(IntPtr.Size);
            ((IntPtr*)names)[0] = layerName;
            extensions = Marshal.AllocHGlobal(2 * IntPtr.Size);
            ((IntPtr*)extensions)[0] = debugUtilsName;
            ((IntPtr*)extensions)[1] = featuresName;

            self = GCHandle.Alloc(this);
            messengerInfo = Marshal.AllocHGlobal(sizeof(DebugUtilsMessengerCreateInfoEXT));
            *(DebugUtilsMessengerCreateInfoEXT*)messengerInfo = MessengerInfo();
            features = Marshal.AllocHGlobal(sizeof(ValidationFeaturesEXT) + enabled.Length * sizeof(ValidationFeatureEnableEXT));
            var list = (ValidationFeatureEnableEXT*)((byte*)features + sizeof(ValidationFeaturesEXT));
            for (int i = 0; i < enabled.Length; i++)
                list[i] = enabled[i];
            *(ValidationFeaturesEXT*)features = new ValidationFeaturesEXT
            {
                SType = StructureType.ValidationFeaturesExt,
                PNext = (void*)messengerInfo,
                EnabledValidationFeatureCount = (uint)enabled.Length,
                PEnabledValidationFeatures = list,
            };

            info->EnabledLayerCount = 1;
            info->PpEnabledLayerNames = (byte**)names;
            info->EnabledExtensionCount = 2;
            info->PpEnabledExtensionNames = (byte**)extensions;
            info->PNext = (void*)features;
        }

        /// <summary>The messenger for the instance's lifetime; the names given to vkCreateInstance can go.</summary>
        internal void Attach(Vk vk, Instance instance)
        {
            var create = (delegate* unmanaged<Instance, DebugUtilsMessengerCreateInfoEXT*, AllocationCallbacks*, DebugUtilsMessengerEXT*, Result>)
                (void*)vk.GetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT");
            DebugUtilsMessengerEXT created;
            VulkanComputeDevice.Check(create(instance, (DebugUtilsMessengerCreateInfoEXT*)messengerInfo, null, &created), "vkCreateDebugUtilsMessengerEXT");
            messenger = created;
            Free(ref layerName);
            Free(ref debugUtilsName);
            Free(ref featuresName);
            Free(ref names);
            Free(ref extensions);
            Free(ref features);
        }

        internal void Detach(Vk vk, Instance instance)
        {
            var destroy = (delegate* unmanaged<Instance, DebugUtilsMessengerEXT, AllocationCallbacks*, void>)
                (void*)vk.GetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT");
            destroy(instance, messenger, null);
        }

        /// <summary>After vkDestroyInstance, which reports to the messenger chained into vkCreateInstance.</summary>
        internal void Release()
        {
            Free(ref messengerInfo);
            if (self.IsAllocated)
                self.Free();
        }

        static bool HasLayer(Vk vk)
        {
            uint count = 0;
            vk.EnumerateInstanceLayerProperties(&count, null);
            var layers = new LayerProperties[count];
            fixed (LayerProperties* p = layers)
                vk.EnumerateInstanceLayerProperties(&count, p);
            foreach (LayerProperties layer in layers)
                if (SilkMarshal.PtrToString((IntPtr)layer.LayerName) == Layer)
                    return true;
            return false;
        }

        DebugUtilsMessengerCreateInfoEXT MessengerInfo() => new DebugUtilsMessengerCreateInfoEXT
        {
            SType = StructureType.DebugUtilsMessengerCreateInfoExt,
            MessageSeverity = DebugUtilsMessageSeverityFlagsEXT.WarningBitExt | DebugUtilsMessageSeverityFlagsEXT.ErrorBitExt,
            MessageType = DebugUtilsMessageTypeFlagsEXT.GeneralBitExt | DebugUtilsMessageTypeFlagsEXT.ValidationBitExt | DebugUtilsMessageTypeFlagsEXT.PerformanceBitExt,
            PfnUserCallback = new PfnDebugUtilsMessengerCallbackEXT(&OnMessage),
            PUserData = (void*)GCHandle.ToIntPtr(self),
        };

        [UnmanagedCallersOnly(CallConvs = new[] { typeof(CallConvCdecl) })]
        static Bool32 OnMessage(DebugUtilsMessageSeverityFlagsEXT severity, DebugUtilsMessageTypeFlagsEXT types, DebugUtilsMessengerCallbackDataEXT* data, void* user)
        {
            var validation = (VulkanValidation)GCHandle.FromIntPtr((IntPtr)user).Target;
            string text = $"{severity} {types}: {SilkMarshal.PtrToString((IntPtr)data->PMessage)}";
            lock (validation.messages)
                validation.messages.Add(text);
            if (validation.echo)
                Console.Error.WriteLine("vulkan validation: " + text);
            // VK_FALSE: the call that triggered the message goes on.
            return false;
        }

        static void Free(ref IntPtr p)
        {
            if (p != IntPtr.Zero)
                Marshal.FreeHGlobal(p);
            p = IntPtr.Zero;
        }
    }
}
