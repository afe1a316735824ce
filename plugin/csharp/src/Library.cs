using System;
using System.Runtime.InteropServices;
using C2g2.Interop;

namespace C2g2
{
    public enum LogLevel
    {
        Error = 1,
        Warning = 2,
        Info = 3,
    }

    /// <summary>Process-wide functions of the library: versions, compute threads, logging, onsets.</summary>
    public static class Library
    {
        /// <summary>The C2G2_ABI_VERSION this binding mirrors.</summary>
        public const int BindingAbiVersion = 1;

        // c2g2_check_struct_size's ids (C2G2_STRUCT_*).
        const int StructRunOptions = 1, StructOptionLimits = 2, StructRetargetOptions = 3, StructExportOptions = 4,
                  StructCharacterLoadOptions = 5, StructStreamOptions = 6;

        static readonly object Sync = new object();
        static volatile bool compatible;
        static Action<LogLevel, string> logCallback;
        static readonly NativeMethods.LogFn LogTrampoline = OnLog;

        /// <summary>The library's version, "0.1.0".</summary>
        public static string Version => Utf8.FromNative(NativeMethods.c2g2_version_string());

        public static int VersionNumber => NativeMethods.c2g2_version_number();

        /// <summary>The library's C2G2_ABI_VERSION.</summary>
        public static int AbiVersion => NativeMethods.c2g2_abi_version();

        /// <summary>
        /// What C2G2_CHECK_ABI() checks for a C program: the ABI version and the size
        /// of every struct this binding declares. Throws C2g2Exception naming what
        /// differs. Every object of the binding checks once, before its first call.
        /// </summary>
        public static void EnsureCompatible()
        {
            if (compatible) return;
            lock (Sync)
            {
                if (compatible) return;
                int status = NativeMethods.c2g2_check_abi(BindingAbiVersion, SizeOf(typeof(NativeModelReader)));
                if (status == 0) status = CheckStruct(StructRunOptions, typeof(NativeRunOptions));
                if (status == 0) status = CheckStruct(StructOptionLimits, typeof(NativeOptionLimits));
                if (status == 0) status = CheckStruct(StructStreamOptions, typeof(NativeStreamOptions));
                if (status == 0) status = CheckStruct(StructRetargetOptions, typeof(NativeRetargetOptions));
                if (status == 0) status = CheckStruct(StructExportOptions, typeof(NativeExportOptions));
                if (status == 0) status = CheckStruct(StructCharacterLoadOptions, typeof(NativeCharacterLoadOptions));
                Errors.Check(status);
                compatible = true;
            }
        }

        static int CheckStruct(int id, Type type)
        {
            return NativeMethods.c2g2_check_struct_size(id, SizeOf(type));
        }

        static UIntPtr SizeOf(Type type)
        {
            return new UIntPtr((uint)Marshal.SizeOf(type));
        }

        /// <summary>The static description of a status ("invalid argument", ...).</summary>
        public static string StatusString(Status status)
        {
            return Utf8.FromNative(NativeMethods.c2g2_status_string((int)status));
        }

        /// <summary>Compute threads of every session without a count of its own (0 = all cores).</summary>
        public static void SetComputeThreads(int threads)
        {
            EnsureCompatible();
            Errors.Check(NativeMethods.c2g2_set_compute_threads(threads));
        }

        /// <summary>
        /// Where the library's messages go (warnings include clipped or near-silent
        /// speech); null restores the default, which writes warnings and errors to
        /// stderr. The callback may run on any thread that calls into the library.
        /// </summary>
        public static void SetLogCallback(Action<LogLevel, string> callback)
        {
            EnsureCompatible();
            lock (Sync)
            {
                logCallback = callback;
                NativeMethods.c2g2_set_log_callback(callback == null ? null : LogTrampoline, IntPtr.Zero);
            }
        }

        [MonoPInvokeCallback(typeof(NativeMethods.LogFn))]
        static void OnLog(int level, IntPtr message, IntPtr userData)
        {
            try
            {
                var callback = logCallback;
                if (callback != null) callback((LogLevel)level, Utf8.FromNative(message));
            }
            catch (Exception)
            {
                // An exception must not cross into native code; a log line is dropped instead.
            }
        }

        /// <summary>The instruction set the fused kernels use under the cap <paramref name="cap"/> on this CPU, $C2G2_ISA applied.</summary>
        public static Isa KernelIsa(Isa cap = Isa.Native)
        {
            EnsureCompatible();
            int isa;
            Errors.Check(NativeMethods.c2g2_kernel_isa((int)cap, out isa));
            return (Isa)isa;
        }

        /// <summary>What a run asking for <paramref name="precision"/> computes in on this CPU (Fp32 or Bf16), $C2G2_PRECISION and $C2G2_ISA applied.</summary>
        public static Precision KernelPrecision(Precision precision = Precision.Default)
        {
            EnsureCompatible();
            int used;
            Errors.Check(NativeMethods.c2g2_kernel_precision((int)precision, out used));
            return (Precision)used;
        }

        /// <summary>Onset times in seconds of mono speech, as the BC metric detects them (sample rate 8000 .. 192000).</summary>
        public static double[] DetectOnsets(float[] samples, int sampleRate = 16000)
        {
            EnsureCompatible();
            if (samples == null) throw new ArgumentNullException("samples");
            return Buffers.Copy<double>((double[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_detect_onsets(samples, samples.LongLength, sampleRate, dst, capacity, out written));
        }

        /// <summary>The compiled-in retarget map presets ("mixamo", "vrm", ...).</summary>
        public static string[] RetargetPresets()
        {
            EnsureCompatible();
            int count;
            Errors.Check(NativeMethods.c2g2_retarget_preset_count(out count));
            var names = new string[count];
            for (int i = 0; i < count; ++i)
            {
                IntPtr name;
                Errors.Check(NativeMethods.c2g2_retarget_preset_name(i, out name));
                names[i] = Utf8.FromNative(name);
            }
            return names;
        }
    }
}
