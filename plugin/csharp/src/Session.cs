using System;
using C2g2.Interop;

namespace C2g2
{
    public enum Sampler
    {
        /// <summary>The pack's sampler_defaults.sampler.</summary>
        Default = -1,
        /// <summary>The official sampler (the pack's schedule, 500 steps).</summary>
        Ddpm = 0,
        /// <summary>The fast sampler (50 steps by default).</summary>
        Ddim = 1,
    }

    /// <summary>Caps on the instruction set of the fused noise-predictor kernels (C2G2_ISA_*).</summary>
    public enum Isa
    {
        /// <summary>All the CPU has (capped by $C2G2_ISA).</summary>
        Native = 0,
        /// <summary>No vector kernels: the libtorch modules run the noise predictor.</summary>
        Portable = 1,
        /// <summary>AVX2 + FMA at most.</summary>
        Avx2 = 2,
        /// <summary>AVX-512 at most.</summary>
        Avx512 = 3,
    }

    /// <summary>What the fused kernels' GEMMs compute in (C2G2_PRECISION_*).</summary>
    public enum Precision
    {
        /// <summary>$C2G2_PRECISION, else float32.</summary>
        Default = 0,
        /// <summary>Float32 throughout.</summary>
        Fp32 = 1,
        /// <summary>bfloat16 GEMM inputs and weights, float32 sums and the rest; float32 where the CPU has no bf16.</summary>
        Bf16 = 2,
    }

    /// <summary>Where the noise predictor runs (C2G2_DEVICE_*). The GPU path has not been run on a GPU yet.</summary>
    public enum Device
    {
        /// <summary>The fused kernels or the libtorch modules.</summary>
        Cpu = 0,
        /// <summary>A CUDA GPU, on a build against a libtorch with CUDA.</summary>
        Cuda = 1,
    }

    /// <summary>
    /// Options of a run (Session.Generate / Inbetween) or, through Session.Configure,
    /// the session's sticky options. A null property keeps its default: the pack's
    /// sampler_defaults, the model's guidance. Ranges: Model.GetOptionLimits().
    /// </summary>
    public sealed class RunOptions
    {
        public Sampler? Sampler { get; set; }
        /// <summary>0 = the sampler's default step count.</summary>
        public long? Steps { get; set; }
        /// <summary>DDIM eta: 0 deterministic .. 1 DDPM-like.</summary>
        public double? DdimEta { get; set; }
        /// <summary>Classifier-free guidance: 0 ignores the speech, 1 plain conditional, more follows it harder.</summary>
        public double? GuidanceScale { get; set; }
        /// <summary>Same seed, options and speech: the same motion.</summary>
        public ulong? Seed { get; set; }
        /// <summary>1 .. MaxThreads, 0 = all cores.</summary>
        public int? Threads { get; set; }
        /// <summary>Reproduce the official scripts' train-mode behaviour.</summary>
        public bool? AsRun { get; set; }
        /// <summary>The fused noise-predictor kernels (AVX2 or AVX-512) where available.</summary>
        public bool? FastKernels { get; set; }
        /// <summary>The most the fused kernels may use (to measure a lesser machine on this one); the lower of it and $C2G2_ISA wins.</summary>
        public Isa? Isa { get; set; }
        /// <summary>What the fused kernels' GEMMs compute in (bf16 where the CPU has AVX-512 bf16 or AMX).</summary>
        public Precision? Precision { get; set; }
        /// <summary>Where the noise predictor runs (CUDA needs a libtorch built with it).</summary>
        public Device? Device { get; set; }
        /// <summary>Frames on each side of a pin that are regenerated.</summary>
        public long? PinRadius { get; set; }

        internal NativeRunOptions ToNative()
        {
            var o = NativeRunOptions.Create();
            if (Sampler.HasValue) o.Sampler = (int)Sampler.Value;
            if (Steps.HasValue) o.Steps = Steps.Value;
            if (DdimEta.HasValue) o.DdimEta = DdimEta.Value;
            if (GuidanceScale.HasValue) o.GuidanceScale = GuidanceScale.Value;
            if (Seed.HasValue) o.Seed = Seed.Value;
            if (Threads.HasValue) o.Threads = Threads.Value;
            if (AsRun.HasValue) o.AsRun = AsRun.Value ? 1 : 0;
            if (FastKernels.HasValue) o.FastKernels = FastKernels.Value ? 1 : 0;
            if (PinRadius.HasValue) o.PinRadius = PinRadius.Value;
            if (Isa.HasValue) o.Isa = (int)Isa.Value;
            if (Precision.HasValue) o.Precision = (int)Precision.Value;
            if (Device.HasValue) o.Device = (int)Device.Value;
            return o;
        }
    }

    /// <summary>What a run makes: the unit motion, and the real-length one when the session has a speaker reference.</summary>
    public sealed class Take : IDisposable
    {
        internal Take(MotionHandle unit, MotionHandle real)
        {
            Unit = new Motion(unit);
            if (real.IsInvalid) real.Dispose();
            else RealLength = new Motion(real);
        }

        public Motion Unit { get; private set; }

        /// <summary>Null without a speaker reference (Session.SetReference).</summary>
        public Motion RealLength { get; private set; }

        public void Dispose()
        {
            Unit.Dispose();
            if (RealLength != null) RealLength.Dispose();
        }
    }

    /// <summary>
    /// Generation state on a model (options, speech, pins, progress callback).
    /// Used by one thread at a time; Cancel may be called from any thread.
    /// </summary>
    public sealed class Session : NativeObject<SessionHandle>
    {
        static readonly NativeMethods.ProgressFn ProgressTrampoline = OnProgress;

        public Session(Model model) : base(Create(model))
        {
        }

        static SessionHandle Create(Model model)
        {
            if (model == null) throw new ArgumentNullException("model");
            SessionHandle h;
            Errors.Check(NativeMethods.c2g2_session_create(model.Handle, out h));
            return h;
        }

        /// <summary>Sets the sticky options (those every later run without RunOptions uses); null properties are left as they are.</summary>
        public Session Configure(RunOptions options)
        {
            if (options == null) throw new ArgumentNullException("options");
            var h = Handle;
            if (options.Sampler.HasValue) Errors.Check(NativeMethods.c2g2_session_set_sampler(h, (int)options.Sampler.Value));
            if (options.Steps.HasValue) Errors.Check(NativeMethods.c2g2_session_set_steps(h, options.Steps.Value));
            if (options.DdimEta.HasValue) Errors.Check(NativeMethods.c2g2_session_set_ddim_eta(h, options.DdimEta.Value));
            if (options.GuidanceScale.HasValue)
                Errors.Check(NativeMethods.c2g2_session_set_guidance_scale(h, options.GuidanceScale.Value));
            if (options.Seed.HasValue) Errors.Check(NativeMethods.c2g2_session_set_seed(h, options.Seed.Value));
            if (options.Threads.HasValue) Errors.Check(NativeMethods.c2g2_session_set_threads(h, options.Threads.Value));
            if (options.AsRun.HasValue) Errors.Check(NativeMethods.c2g2_session_set_as_run(h, options.AsRun.Value ? 1 : 0));
            if (options.FastKernels.HasValue)
                Errors.Check(NativeMethods.c2g2_session_set_fast_kernels(h, options.FastKernels.Value ? 1 : 0));
            if (options.Isa.HasValue) Errors.Check(NativeMethods.c2g2_session_set_isa(h, (int)options.Isa.Value));
            if (options.Precision.HasValue)
                Errors.Check(NativeMethods.c2g2_session_set_precision(h, (int)options.Precision.Value));
            if (options.Device.HasValue) Errors.Check(NativeMethods.c2g2_session_set_device(h, (int)options.Device.Value));
            if (options.PinRadius.HasValue) SetPinRadius(options.PinRadius.Value);
            return this;
        }

        /// <summary>
        /// Called once per sampler step with (steps done, total); return true to cancel
        /// (the run then throws CancelledException). Runs on the thread that generates.
        /// An exception it throws cancels the run and becomes the CancelledException's
        /// InnerException. Null removes it.
        /// </summary>
        public void SetProgress(Func<long, long, bool> callback)
        {
            IntPtr userData;
            var state = Handle.Callbacks(out userData);
            state.Callback = callback;
            Errors.Check(NativeMethods.c2g2_session_set_progress_callback(Handle, callback == null ? null : ProgressTrampoline,
                                                                          callback == null ? IntPtr.Zero : userData));
        }

        [MonoPInvokeCallback(typeof(NativeMethods.ProgressFn))]
        static int OnProgress(long done, long total, IntPtr userData)
        {
            var state = CallbackState.From(userData);
            if (state == null) return 1;
            try
            {
                var callback = state.Callback as Func<long, long, bool>;
                return callback != null && callback(done, total) ? 1 : 0;
            }
            catch (Exception e)
            {
                state.Error = e;
                return 1;
            }
        }

        /// <summary>seed_frame_count × pose_dim unit direction vectors seeding the take; null restores the dataset mean pose.</summary>
        public void SetSeedPoses(float[] dirs)
        {
            Errors.Check(NativeMethods.c2g2_session_set_seed_poses(Handle, dirs, Buffers.Size(dirs)));
        }

        /// <summary>The first seed_frame_count frames of a unit motion of the model's skeleton.</summary>
        public void SetSeedPoses(Motion motion)
        {
            Errors.Check(NativeMethods.c2g2_session_set_seed_poses_from_motion(Handle, motion.Handle));
        }

        /// <summary>Real-length output: pose_dim real-length bone vectors of the speaker; null turns it off.</summary>
        public void SetReference(float[] boneVectors)
        {
            Errors.Check(NativeMethods.c2g2_session_set_reference(Handle, boneVectors, Buffers.Size(boneVectors)));
        }

        /// <summary>Frame <paramref name="frame"/> of a real-length motion as the reference.</summary>
        public void SetReference(Motion motion, long frame = 0)
        {
            Errors.Check(NativeMethods.c2g2_session_set_reference_from_motion(Handle, motion.Handle, frame));
        }

        /// <summary>A speaker profile (.json) or a real-length motion file, whose frame <paramref name="frame"/> is used.</summary>
        public void SetReferenceFile(string path, long frame = 0)
        {
            Errors.Check(NativeMethods.c2g2_session_set_reference_file(Handle, Utf8.ToNative(path), frame));
        }

        /// <summary>The speech to gesture to (WAV, FLAC, OGG, ...; any rate and channel count).</summary>
        public void SetSpeechFile(string path)
        {
            Errors.Check(NativeMethods.c2g2_session_set_speech_file(Handle, Utf8.ToNative(path)));
        }

        /// <summary>An encoded file in memory.</summary>
        public void SetSpeechEncoded(byte[] data)
        {
            if (data == null) throw new ArgumentNullException("data");
            Errors.Check(NativeMethods.c2g2_session_set_speech_encoded(Handle, data, Buffers.Size(data)));
        }

        /// <summary>Float samples in [-1, 1], interleaved when channels &gt; 1.</summary>
        public void SetSpeechSamples(float[] interleaved, int sampleRate = 16000, int channels = 1)
        {
            if (interleaved == null) throw new ArgumentNullException("interleaved");
            if (channels < 1) throw new ArgumentOutOfRangeException("channels", "channels must be at least 1");
            Errors.Check(NativeMethods.c2g2_session_set_speech_samples(Handle, interleaved, interleaved.LongLength / channels,
                                                                       channels, sampleRate));
        }

        /// <summary>Samples of the speech at 16 kHz mono.</summary>
        public long SpeechSampleCount => Get((out long v) => NativeMethods.c2g2_session_speech_sample_count(Handle, out v));

        /// <summary>Frames a take of the current speech has.</summary>
        public long TakeFrameCount => Get((out long v) => NativeMethods.c2g2_session_take_frame_count(Handle, out v));

        /// <summary>The session's speech as 16 kHz mono samples.</summary>
        public float[] CopySpeech()
        {
            return Buffers.Copy<float>((float[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_session_copy_speech(Handle, dst, capacity, out written));
        }

        /// <summary>A take covering the whole speech; options (null: the sticky ones) for this run only.</summary>
        public Take Generate(RunOptions options = null)
        {
            MotionHandle unit, real;
            int status;
            var callbacks = BeginRun();
            if (options == null)
            {
                status = NativeMethods.c2g2_session_generate_with_options(Handle, IntPtr.Zero, out unit, out real);
            }
            else
            {
                var o = options.ToNative();
                status = NativeMethods.c2g2_session_generate_with_options(Handle, ref o, out unit, out real);
            }
            return EndRun(status, callbacks, unit, real);
        }

        /// <summary>Regenerates frames [begin, end) of <paramref name="keep"/> and keeps every other frame (the frames next to the interval blend).</summary>
        public Take Inbetween(Motion keep, long begin, long end, RunOptions options = null)
        {
            if (keep == null) throw new ArgumentNullException("keep");
            MotionHandle unit, real;
            int status;
            var callbacks = BeginRun();
            if (options == null)
            {
                status = NativeMethods.c2g2_session_inbetween_with_options(Handle, IntPtr.Zero, keep.Handle, begin, end, out unit,
                                                                           out real);
            }
            else
            {
                var o = options.ToNative();
                status = NativeMethods.c2g2_session_inbetween_with_options(Handle, ref o, keep.Handle, begin, end, out unit, out real);
            }
            return EndRun(status, callbacks, unit, real);
        }

        CallbackState BeginRun()
        {
            IntPtr unused;
            var state = Handle.Callbacks(out unused);
            state.Error = null;
            return state;
        }

        static Take EndRun(int status, CallbackState callbacks, MotionHandle unit, MotionHandle real)
        {
            if (status != 0)
            {
                unit.Dispose();
                real.Dispose();
                var error = callbacks.Error;
                callbacks.Error = null;
                throw Errors.Exception(status, error);
            }
            return new Take(unit, real);
        }

        /// <summary>Asks the run in flight to stop (it throws CancelledException within one sampler step). Any thread; a cancel between runs does nothing.</summary>
        public void Cancel()
        {
            Errors.Check(NativeMethods.c2g2_session_cancel(Handle));
        }

        /// <summary>Pins the take to a pose (pose_dim unit direction vectors) at <paramref name="frame"/>.</summary>
        public void SetPin(long frame, float[] dirs)
        {
            if (dirs == null) throw new ArgumentNullException("dirs");
            Errors.Check(NativeMethods.c2g2_session_set_pin(Handle, frame, dirs, Buffers.Size(dirs)));
        }

        /// <summary>Frame <paramref name="motionFrame"/> of a unit motion as the pin at <paramref name="frame"/>.</summary>
        public void SetPin(long frame, Motion motion, long motionFrame)
        {
            Errors.Check(NativeMethods.c2g2_session_set_pin_from_motion(Handle, frame, motion.Handle, motionFrame));
        }

        public void RemovePin(long frame)
        {
            Errors.Check(NativeMethods.c2g2_session_remove_pin(Handle, frame));
        }

        public void ClearPins()
        {
            Errors.Check(NativeMethods.c2g2_session_clear_pins(Handle));
        }

        /// <summary>The pinned frames, ascending.</summary>
        public long[] PinFrames()
        {
            return Buffers.Copy<long>((long[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_session_pin_frames(Handle, dst, capacity, out written));
        }

        /// <summary>Frames on each side of a pin that are regenerated to lead into it (1 .. 60, default 8).</summary>
        public void SetPinRadius(long frames)
        {
            Errors.Check(NativeMethods.c2g2_session_set_pin_radius(Handle, frames));
        }
    }
}
