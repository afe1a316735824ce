using System;
using System.Runtime.InteropServices;

namespace C2g2.Interop
{
    // The public structs of c2g2.h and c2g2_plugin.h, field for field (the
    // names in PascalCase). Every one starts with StructSize, which tells the
    // library how many fields the caller knows: set it to Marshal.SizeOf of
    // the struct, as Create() does. The layouts are checked against the C
    // compiler's sizeof and offsetof by plugin/csharp/tests/AbiCheck.cs.

    /// <summary>c2g2_model_reader: a user-supplied source of a pack's two files.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct NativeModelReader
    {
        public uint StructSize;
        public uint Reserved;
        public IntPtr UserData;
        /// <summary>int64_t (*size)(const char* name, void* user_data): a NativeMethods.ModelReaderSizeFn.</summary>
        public IntPtr Size;
        /// <summary>int64_t (*read)(name, offset, dst, size, user_data): a NativeMethods.ModelReaderReadFn.</summary>
        public IntPtr Read;
    }

    /// <summary>c2g2_run_options: the options of one run.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct NativeRunOptions
    {
        public uint StructSize;
        public uint Reserved;
        public int Sampler;
        public int Threads;
        public long Steps;
        public double DdimEta;
        public double GuidanceScale;
        public ulong Seed;
        public int AsRun;
        public int FastKernels;
        public long PinRadius;
        /// <summary>A C2G2_ISA_* cap (C2g2.Isa).</summary>
        public int Isa;
        /// <summary>A C2G2_PRECISION_* choice (C2g2.Precision).</summary>
        public int Precision;
        /// <summary>A C2G2_DEVICE_* choice (C2g2.Device).</summary>
        public int Device;

        /// <summary>Every field at the library's default (c2g2_run_options_init), StructSize this struct's size.</summary>
        public static NativeRunOptions Create()
        {
            return StructDefaults.Of<NativeRunOptions>(NativeMethods.c2g2_run_options_init);
        }
    }

    /// <summary>c2g2_option_limits: the range and default of every run option for a model.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct NativeOptionLimits
    {
        public uint StructSize;
        public uint Reserved;
        public int DefaultSampler;
        public int MaxThreads;
        public long DefaultDdpmSteps;
        public long MaxDdpmSteps;
        public long DefaultDdimSteps;
        public long MaxDdimSteps;
        public double DefaultDdimEta;
        public double MaxDdimEta;
        public double DefaultGuidanceScale;
        public double MaxGuidanceScale;
        public ulong DefaultSeed;
        public long DefaultPinRadius;
        public long MinPinRadius;
        public long MaxPinRadius;

        public static NativeOptionLimits Create()
        {
            return StructDefaults.Of<NativeOptionLimits>(NativeMethods.c2g2_option_limits_init);
        }
    }

    /// <summary>c2g2_stream_options: how a live stream samples.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct NativeStreamOptions
    {
        public uint StructSize;
        public uint Reserved;
        public double LookaheadSeconds;
        public int HopFrames;
        public int Threads;
        public long Steps;
        public double DdimEta;
        public double GuidanceScale;
        public ulong Seed;
        public int FastKernels;
        public int WorkerThread;
        public double HistorySeconds;
        public long KeyframeRadius;
        /// <summary>A C2G2_ISA_* cap (C2g2.Isa).</summary>
        public int Isa;
        /// <summary>A C2G2_PRECISION_* choice (C2g2.Precision).</summary>
        public int Precision;
        /// <summary>A C2G2_DEVICE_* choice (C2g2.Device).</summary>
        public int Device;

        public static NativeStreamOptions Create()
        {
            return StructDefaults.Of<NativeStreamOptions>(NativeMethods.c2g2_stream_options_init);
        }
    }

    /// <summary>c2g2_character_load_options.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct NativeCharacterLoadOptions
    {
        public uint StructSize;
        public uint Reserved;
        public int AllowOutsideUris;

        public static NativeCharacterLoadOptions Create()
        {
            return StructDefaults.Of<NativeCharacterLoadOptions>(NativeMethods.c2g2_character_load_options_init);
        }
    }

    /// <summary>c2g2_retarget_options. Mask and BaseClip point to UTF-8 strings (or are zero).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct NativeRetargetOptions
    {
        public uint StructSize;
        public uint Reserved;
        public IntPtr Mask;
        public IntPtr BaseClip;
        public double Weight;
        public int BodyCorrection;
        public int Proportions;

        public static NativeRetargetOptions Create()
        {
            return StructDefaults.Of<NativeRetargetOptions>(NativeMethods.c2g2_retarget_options_init);
        }
    }

    /// <summary>c2g2_export_options. AnimationName points to a UTF-8 string (or is zero).</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct NativeExportOptions
    {
        public uint StructSize;
        public uint Reserved;
        public IntPtr AnimationName;
        public IntPtr Markers;  // NativeMarker[MarkerCount]
        public UIntPtr MarkerCount;

        public static NativeExportOptions Create()
        {
            return StructDefaults.Of<NativeExportOptions>(NativeMethods.c2g2_export_options_init);
        }
    }

    [StructLayout(LayoutKind.Sequential)]
    public struct NativeMarker
    {
        public double Seconds;
        public IntPtr Kind;   // UTF-8
        public IntPtr Label;  // UTF-8, or IntPtr.Zero
    }

    /// <summary>c2g2_body_capsule: a capsule of the body, its ends in the rest pose.</summary>
    [StructLayout(LayoutKind.Sequential)]
    public struct NativeBodyCapsule
    {
        public int Joint;
        public int Part;  // C2G2_BODY_PART_*
        public int Side;  // 0 middle, 1 left, 2 right
        public float Ax, Ay, Az;
        public float Bx, By, Bz;
        public float Radius;
    }

    internal static class StructDefaults
    {
        // A library newer than this binding has larger structs, and its
        // *_init functions write their whole size: they write into this much
        // zeroed scratch memory, of which the fields the binding knows are kept.
        const int ScratchBytes = 4096;
        static readonly byte[] Zeros = new byte[ScratchBytes];

        internal static T Of<T>(Action<IntPtr> init) where T : struct
        {
            int size = Marshal.SizeOf(typeof(T));
            IntPtr scratch = Marshal.AllocHGlobal(ScratchBytes);
            try
            {
                Marshal.Copy(Zeros, 0, scratch, ScratchBytes);
                init(scratch);
                Marshal.WriteInt32(scratch, 0, size);  // struct_size: the fields this binding knows
                return (T)Marshal.PtrToStructure(scratch, typeof(T));
            }
            finally
            {
                Marshal.FreeHGlobal(scratch);
            }
        }
    }
}
