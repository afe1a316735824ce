using System;
using System.Runtime.InteropServices;
using C2g2.Interop;

namespace C2g2
{
    /// <summary>
    /// A source of a model pack's two files ("manifest.json", "weights.safetensors")
    /// other than a folder: engine pak files, archives, virtual file systems.
    /// Called on the loading thread, during Model.FromSource only.
    /// </summary>
    public interface IModelFileSource
    {
        /// <summary>The size of the file in bytes, or -1 when it does not exist.</summary>
        long GetSize(string name);

        /// <summary>Reads up to <paramref name="count"/> bytes at <paramref name="offset"/> into buffer[0 .. count); returns the bytes read (fewer only at the end of the file).</summary>
        int Read(string name, long offset, byte[] buffer, int count);
    }

    /// <summary>Every run option's range and the value a run uses when it is left at its default, for one model.</summary>
    public sealed class OptionLimits
    {
        internal OptionLimits(NativeOptionLimits l)
        {
            DefaultSampler = (Sampler)l.DefaultSampler;
            MaxThreads = l.MaxThreads;
            DefaultDdpmSteps = l.DefaultDdpmSteps;
            MaxDdpmSteps = l.MaxDdpmSteps;
            DefaultDdimSteps = l.DefaultDdimSteps;
            MaxDdimSteps = l.MaxDdimSteps;
            DefaultDdimEta = l.DefaultDdimEta;
            MaxDdimEta = l.MaxDdimEta;
            DefaultGuidanceScale = l.DefaultGuidanceScale;
            MaxGuidanceScale = l.MaxGuidanceScale;
            DefaultSeed = l.DefaultSeed;
            DefaultPinRadius = l.DefaultPinRadius;
            MinPinRadius = l.MinPinRadius;
            MaxPinRadius = l.MaxPinRadius;
        }

        public Sampler DefaultSampler { get; private set; }
        public int MaxThreads { get; private set; }
        public long DefaultDdpmSteps { get; private set; }
        public long MaxDdpmSteps { get; private set; }
        public long DefaultDdimSteps { get; private set; }
        public long MaxDdimSteps { get; private set; }
        public double DefaultDdimEta { get; private set; }
        public double MaxDdimEta { get; private set; }
        public double DefaultGuidanceScale { get; private set; }
        public double MaxGuidanceScale { get; private set; }
        public ulong DefaultSeed { get; private set; }
        public long DefaultPinRadius { get; private set; }
        public long MinPinRadius { get; private set; }
        public long MaxPinRadius { get; private set; }
    }

    /// <summary>Loaded weights; immutable, shareable by any number of threads, sessions and streams.</summary>
    public sealed class Model : NativeObject<ModelHandle>
    {
        static readonly NativeMethods.ModelReaderSizeFn SizeTrampoline = OnSize;
        static readonly NativeMethods.ModelReaderReadFn ReadTrampoline = OnRead;
        const int ReadChunk = 1 << 20;

        Model(ModelHandle handle) : base(handle)
        {
        }

        /// <summary>A pack directory (manifest.json and weights.safetensors).</summary>
        public static Model Load(string packDir)
        {
            Library.EnsureCompatible();
            ModelHandle h;
            Errors.Check(NativeMethods.c2g2_model_load_from_file(Utf8.ToNative(packDir), out h));
            return new Model(h);
        }

        /// <summary>The two files of a pack, already in memory (copied); label names the source in messages.</summary>
        public static Model FromMemory(byte[] manifestJson, byte[] weights, string label = null)
        {
            Library.EnsureCompatible();
            if (manifestJson == null) throw new ArgumentNullException("manifestJson");
            if (weights == null) throw new ArgumentNullException("weights");
            ModelHandle h;
            Errors.Check(NativeMethods.c2g2_model_load_from_memory(manifestJson, Buffers.Size(manifestJson), weights,
                                                                   Buffers.Size(weights), Utf8.ToNative(label), out h));
            return new Model(h);
        }

        /// <summary>A pack whose files come from <paramref name="source"/>.</summary>
        public static Model FromSource(IModelFileSource source, string label = null)
        {
            Library.EnsureCompatible();
            if (source == null) throw new ArgumentNullException("source");
            var state = new SourceState { Source = source };
            GCHandle user = GCHandle.Alloc(state);
            try
            {
                var reader = new NativeModelReader
                {
                    StructSize = (uint)Marshal.SizeOf(typeof(NativeModelReader)),
                    UserData = GCHandle.ToIntPtr(user),
                    Size = Marshal.GetFunctionPointerForDelegate(SizeTrampoline),
                    Read = Marshal.GetFunctionPointerForDelegate(ReadTrampoline),
                };
                ModelHandle h;
                int status = NativeMethods.c2g2_model_load_from_reader(ref reader, Utf8.ToNative(label), out h);
                if (status != 0) throw Errors.Exception(status, state.Error);
                return new Model(h);
            }
            finally
            {
                user.Free();
            }
        }

        sealed class SourceState
        {
            public IModelFileSource Source;
            public Exception Error;
            public byte[] Buffer;
        }

        [MonoPInvokeCallback(typeof(NativeMethods.ModelReaderSizeFn))]
        static long OnSize(IntPtr name, IntPtr userData)
        {
            var state = (SourceState)GCHandle.FromIntPtr(userData).Target;
            try
            {
                return state.Source.GetSize(Utf8.FromNative(name));
            }
            catch (Exception e)
            {
                state.Error = e;
                return -1;
            }
        }

        [MonoPInvokeCallback(typeof(NativeMethods.ModelReaderReadFn))]
        static long OnRead(IntPtr name, ulong offset, IntPtr dst, UIntPtr size, IntPtr userData)
        {
            var state = (SourceState)GCHandle.FromIntPtr(userData).Target;
            try
            {
                string file = Utf8.FromNative(name);
                long wanted = (long)size.ToUInt64(), done = 0;
                if (state.Buffer == null) state.Buffer = new byte[ReadChunk];
                while (done < wanted)
                {
                    int chunk = (int)Math.Min(ReadChunk, wanted - done);
                    int got = state.Source.Read(file, (long)offset + done, state.Buffer, chunk);
                    if (got < 0) return -1;
                    if (got == 0) break;
                    Marshal.Copy(state.Buffer, 0, new IntPtr(dst.ToInt64() + done), got);
                    done += got;
                }
                return done;
            }
            catch (Exception e)
            {
                state.Error = e;
                return -1;
            }
        }

        public string Name => GetString((out IntPtr v) => NativeMethods.c2g2_model_name(Handle, out v));

        /// <summary>"ted_expressive" or "ted_gesture".</summary>
        public string Skeleton => GetString((out IntPtr v) => NativeMethods.c2g2_model_skeleton(Handle, out v));

        /// <summary>Motion frames per second (15 for the TED skeletons).</summary>
        public double Fps => Get((out double v) => NativeMethods.c2g2_model_fps(Handle, out v));

        /// <summary>Floats per frame of a motion (bones × 3).</summary>
        public int PoseDim => Get((out int v) => NativeMethods.c2g2_model_pose_dim(Handle, out v));

        public int SeedFrameCount => Get((out int v) => NativeMethods.c2g2_model_seed_frame_count(Handle, out v));

        public bool HasSpeakerDecoder => Get((out int v) => NativeMethods.c2g2_model_has_speaker_decoder(Handle, out v)) != 0;

        public double GuidanceScale => Get((out double v) => NativeMethods.c2g2_model_guidance_scale(Handle, out v));

        public long ParameterCount => Get((out long v) => NativeMethods.c2g2_model_parameter_count(Handle, out v));

        /// <summary>The pack's manifest.json as loaded.</summary>
        public string ManifestJson => GetString((out IntPtr v) => NativeMethods.c2g2_model_manifest_json(Handle, out v));

        public OptionLimits GetOptionLimits()
        {
            var limits = NativeOptionLimits.Create();
            Errors.Check(NativeMethods.c2g2_model_option_limits(Handle, ref limits));
            return new OptionLimits(limits);
        }
    }
}
