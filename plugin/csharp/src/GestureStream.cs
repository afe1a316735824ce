using System;
using System.Collections.Generic;
using C2g2.Interop;

namespace C2g2
{
    /// <summary>How a live stream samples; a null property keeps the library's default.</summary>
    public sealed class StreamOptions
    {
        /// <summary>Future speech each frame is sampled with, in seconds (default 0.5).</summary>
        public double? LookaheadSeconds { get; set; }
        /// <summary>Frames per hop, 1 .. 30 (default 2).</summary>
        public int? HopFrames { get; set; }
        /// <summary>Compute threads of the hops, 0 = all cores (default 1).</summary>
        public int? Threads { get; set; }
        /// <summary>DDIM steps per hop (default 10).</summary>
        public long? Steps { get; set; }
        public double? DdimEta { get; set; }
        public double? GuidanceScale { get; set; }
        public ulong? Seed { get; set; }
        public bool? FastKernels { get; set; }
        /// <summary>True: the stream's own thread computes the hops; false (default): call Process.</summary>
        public bool WorkerThread { get; set; }
        /// <summary>How long poses stay readable, 3 .. 86400 s (default 60).</summary>
        public double? HistorySeconds { get; set; }
        /// <summary>Frames on each side of a keyframe that lead into it (default 8).</summary>
        public long? KeyframeRadius { get; set; }
        /// <summary>The most the fused kernels may use.</summary>
        public Isa? Isa { get; set; }
        /// <summary>What the fused kernels' GEMMs compute in.</summary>
        public Precision? Precision { get; set; }
        /// <summary>Where the noise predictor runs (CUDA needs a libtorch built with it).</summary>
        public Device? Device { get; set; }

        internal NativeStreamOptions ToNative()
        {
            var o = NativeStreamOptions.Create();
            if (LookaheadSeconds.HasValue) o.LookaheadSeconds = LookaheadSeconds.Value;
            if (HopFrames.HasValue) o.HopFrames = HopFrames.Value;
            if (Threads.HasValue) o.Threads = Threads.Value;
            if (Steps.HasValue) o.Steps = Steps.Value;
            if (DdimEta.HasValue) o.DdimEta = DdimEta.Value;
            if (GuidanceScale.HasValue) o.GuidanceScale = GuidanceScale.Value;
            if (Seed.HasValue) o.Seed = Seed.Value;
            if (FastKernels.HasValue) o.FastKernels = FastKernels.Value ? 1 : 0;
            o.WorkerThread = WorkerThread ? 1 : 0;
            if (HistorySeconds.HasValue) o.HistorySeconds = HistorySeconds.Value;
            if (KeyframeRadius.HasValue) o.KeyframeRadius = KeyframeRadius.Value;
            if (Isa.HasValue) o.Isa = (int)Isa.Value;
            if (Precision.HasValue) o.Precision = (int)Precision.Value;
            if (Device.HasValue) o.Device = (int)Device.Value;
            return o;
        }
    }

    public enum StreamEventKind
    {
        /// <summary>A gesture stroke ends (a motion beat).</summary>
        Stroke = 0,
        /// <summary>An onset of the speech the stream heard.</summary>
        SpeechOnset = 1,
    }

    public struct StreamEvent
    {
        /// <summary>Other values than StreamEventKind's may come from newer libraries: skip those.</summary>
        public StreamEventKind Kind;
        /// <summary>Seconds of the speech's clock.</summary>
        public double Seconds;
    }

    /// <summary>
    /// A character that gestures while it speaks: push speech as it arrives, read
    /// poses back a bounded time later. Every method may be called from any thread
    /// (one thread pushes, any reads); Dispose must not race another call.
    /// </summary>
    public sealed class GestureStream : NativeObject<StreamHandle>
    {
        static readonly NativeMethods.StreamReadyFn ReadyTrampoline = OnReady;
        readonly int poseDim;

        // Streams with a worker thread, stopped when the runtime unloads (a Unity
        // domain reload, process exit): a worker must not call into unloaded code,
        // and Mono waits at exit for threads that called back into managed code.
        static readonly List<WeakReference> Workers = new List<WeakReference>();
        static bool unloadHooked;

        public GestureStream(Model model, StreamOptions options = null) : base(Create(model, options))
        {
            poseDim = model.PoseDim;
            if (options != null && options.WorkerThread) StopOnUnload(Handle);
        }

        static void StopOnUnload(StreamHandle handle)
        {
            lock (Workers)
            {
                Workers.RemoveAll(w => !w.IsAlive);
                Workers.Add(new WeakReference(handle));
                if (unloadHooked) return;
                unloadHooked = true;
                AppDomain.CurrentDomain.DomainUnload += StopWorkers;
                AppDomain.CurrentDomain.ProcessExit += StopWorkers;
            }
        }

        static void StopWorkers(object sender, EventArgs e)
        {
            lock (Workers)
            {
                foreach (var w in Workers)
                {
                    var handle = w.Target as StreamHandle;
                    if (handle != null) handle.Dispose();
                }
                Workers.Clear();
            }
        }

        static StreamHandle Create(Model model, StreamOptions options)
        {
            if (model == null) throw new ArgumentNullException("model");
            var o = (options ?? new StreamOptions()).ToNative();
            StreamHandle h;
            Errors.Check(NativeMethods.c2g2_stream_create(model.Handle, ref o, out h));
            return h;
        }

        /// <summary>Floats per pose (ReadFrame's and ReadTime's buffers).</summary>
        public int PoseDim => poseDim;

        /// <summary>Float samples in [-1, 1], interleaved when channels &gt; 1. Cheap: never computes a hop.</summary>
        public void Push(float[] interleaved, int sampleRate = 16000, int channels = 1)
        {
            if (interleaved == null) throw new ArgumentNullException("interleaved");
            Errors.Check(NativeMethods.c2g2_stream_push_float(Handle, interleaved, interleaved.LongLength / Math.Max(channels, 1),
                                                              channels, sampleRate));
        }

        /// <summary>16-bit samples, interleaved when channels &gt; 1.</summary>
        public void Push(short[] interleaved, int sampleRate = 16000, int channels = 1)
        {
            if (interleaved == null) throw new ArgumentNullException("interleaved");
            Errors.Check(NativeMethods.c2g2_stream_push_int16(Handle, interleaved, interleaved.LongLength / Math.Max(channels, 1),
                                                              channels, sampleRate));
        }

        /// <summary>The speech is over: its last frames are computed with silence after it.</summary>
        public void EndSpeech()
        {
            Errors.Check(NativeMethods.c2g2_stream_end_speech(Handle));
        }

        /// <summary>Back to the start for the next line (speech, poses, keyframes and events cleared).</summary>
        public void Reset()
        {
            Errors.Check(NativeMethods.c2g2_stream_reset(Handle));
        }

        /// <summary>The stream passes exactly through <paramref name="dirs"/> (pose_dim unit direction floats) at the frame nearest <paramref name="seconds"/>.</summary>
        public void InsertKeyframe(double seconds, float[] dirs)
        {
            if (dirs == null) throw new ArgumentNullException("dirs");
            Errors.Check(NativeMethods.c2g2_stream_insert_keyframe(Handle, seconds, dirs, Buffers.Size(dirs)));
        }

        public void InsertKeyframe(double seconds, Motion motion, long motionFrame = 0)
        {
            Errors.Check(NativeMethods.c2g2_stream_insert_keyframe_from_motion(Handle, seconds, motion.Handle, motionFrame));
        }

        /// <summary>The line starts from these poses (1 to 4 poses of pose_dim floats, flat); before the first frames are computed.</summary>
        public void StartFrom(float[] dirs)
        {
            if (dirs == null) throw new ArgumentNullException("dirs");
            Errors.Check(NativeMethods.c2g2_stream_start_from(Handle, dirs, Buffers.Size(dirs)));
        }

        /// <summary>Real-length output: pose_dim real-length bone vectors of the speaker; null removes it. Before the first frames are computed, or after Reset, which keeps it.</summary>
        public void SetReference(float[] boneVectors)
        {
            Errors.Check(NativeMethods.c2g2_stream_set_reference(Handle, boneVectors, Buffers.Size(boneVectors)));
        }

        /// <summary>Frame <paramref name="frame"/> of a real-length motion as the reference.</summary>
        public void SetReference(Motion motion, long frame = 0)
        {
            Errors.Check(NativeMethods.c2g2_stream_set_reference_from_motion(Handle, motion.Handle, frame));
        }

        /// <summary>A speaker profile (.json) or a real-length motion file, whose frame <paramref name="frame"/> is used.</summary>
        public void SetReferenceFile(string path, long frame = 0)
        {
            Errors.Check(NativeMethods.c2g2_stream_set_reference_file(Handle, Utf8.ToNative(path), frame));
        }

        /// <summary>Computes every hop that is due on this thread; returns the frames ready.</summary>
        public long Process()
        {
            return Get((out long v) => NativeMethods.c2g2_stream_process(Handle, out v));
        }

        /// <summary>Process for several streams (without worker threads) in one call: hops due together in streams
        /// that sample alike run as one batch. Returns the hops computed.</summary>
        public static long ProcessAll(params GestureStream[] streams)
        {
            if (streams == null) throw new ArgumentNullException("streams");
            var pointers = new IntPtr[streams.Length];
            var held = new bool[streams.Length];
            try
            {
                for (int i = 0; i < streams.Length; ++i)
                {
                    if (streams[i] == null) throw new ArgumentNullException("streams");
                    streams[i].Handle.DangerousAddRef(ref held[i]);
                    pointers[i] = streams[i].Handle.DangerousGetHandle();
                }
                long hops;
                Errors.Check(NativeMethods.c2g2_streams_process(pointers, (UIntPtr)pointers.Length, out hops));
                return hops;
            }
            finally
            {
                for (int i = 0; i < streams.Length; ++i)
                    if (held[i]) streams[i].Handle.DangerousRelease();
            }
        }

        /// <summary>Called on the computing thread after each hop with the frames now readable; null removes it.</summary>
        public void SetReadyCallback(Action<long> callback)
        {
            IntPtr userData;
            var state = Handle.Callbacks(out userData);
            state.Callback = callback;
            Errors.Check(NativeMethods.c2g2_stream_set_ready_callback(Handle, callback == null ? null : ReadyTrampoline,
                                                                      callback == null ? IntPtr.Zero : userData));
        }

        [MonoPInvokeCallback(typeof(NativeMethods.StreamReadyFn))]
        static void OnReady(long framesReady, IntPtr userData)
        {
            var state = CallbackState.From(userData);
            if (state == null) return;
            try
            {
                var callback = state.Callback as Action<long>;
                if (callback != null) callback(framesReady);
            }
            catch (Exception e)
            {
                state.Error = e;  // must not cross into native code
            }
        }

        public long FramesReady => Get((out long v) => NativeMethods.c2g2_stream_frames_ready(Handle, out v));

        /// <summary>True once EndSpeech was called and every frame of the speech is readable.</summary>
        public bool Finished => Get((out int v) => NativeMethods.c2g2_stream_finished(Handle, out v)) != 0;

        /// <summary>The longest wait in seconds from a sample's arrival to its pose, compute time aside.</summary>
        public double LatencySeconds => Get((out double v) => NativeMethods.c2g2_stream_latency_seconds(Handle, out v));

        /// <summary>How far behind the speech clock to read so that the poses are ready: the latency, one frame,
        /// the longest chunk pushed and twice the slowest hop's compute so far. Read it once a line's first chunk
        /// is pushed.</summary>
        public double PlaybackDelaySeconds =>
            Get((out double v) => NativeMethods.c2g2_stream_playback_delay_seconds(Handle, out v));

        /// <summary>The pose of frame <paramref name="frame"/>; NotReadyException when not computed yet.</summary>
        public float[] ReadFrame(long frame)
        {
            var pose = new float[poseDim];
            Errors.Check(Read(frame, 0, true, false, pose));
            return pose;
        }

        /// <summary>The pose at <paramref name="seconds"/> (blended between frames); NotReadyException when not computed yet.</summary>
        public float[] ReadTime(double seconds)
        {
            var pose = new float[poseDim];
            Errors.Check(Read(0, seconds, false, false, pose));
            return pose;
        }

        /// <summary>As ReadTime, into <paramref name="pose"/> (PoseDim floats) without allocating; false when the pose is not computed yet.</summary>
        public bool TryReadTime(double seconds, float[] pose)
        {
            return TryRead(seconds, false, pose);
        }

        /// <summary>The real-length bone vectors of frame <paramref name="frame"/> (needs SetReference); NotReadyException when not computed yet.</summary>
        public float[] ReadFrameReal(long frame)
        {
            var pose = new float[poseDim];
            Errors.Check(Read(frame, 0, true, true, pose));
            return pose;
        }

        /// <summary>The real-length bone vectors at <paramref name="seconds"/> (blended between frames; needs SetReference).</summary>
        public float[] ReadTimeReal(double seconds)
        {
            var pose = new float[poseDim];
            Errors.Check(Read(0, seconds, false, true, pose));
            return pose;
        }

        /// <summary>As ReadTimeReal, into <paramref name="pose"/> (PoseDim floats) without allocating; false when the pose is not computed yet.</summary>
        public bool TryReadTimeReal(double seconds, float[] pose)
        {
            return TryRead(seconds, true, pose);
        }

        bool TryRead(double seconds, bool real, float[] pose)
        {
            Buffers.Require(pose, poseDim, "pose");
            int status = Read(0, seconds, false, real, pose);
            if (status == (int)Status.NotReady) return false;
            Errors.Check(status);
            return true;
        }

        int Read(long frame, double seconds, bool byFrame, bool real, float[] pose)
        {
            UIntPtr written;
            var capacity = Buffers.Size(pose);
            if (real)
                return byFrame ? NativeMethods.c2g2_stream_read_frame_real(Handle, frame, pose, capacity, out written)
                               : NativeMethods.c2g2_stream_read_time_real(Handle, seconds, pose, capacity, out written);
            return byFrame ? NativeMethods.c2g2_stream_read_frame(Handle, frame, pose, capacity, out written)
                           : NativeMethods.c2g2_stream_read_time(Handle, seconds, pose, capacity, out written);
        }

        /// <summary>The oldest event not taken yet; false when none waits.</summary>
        public bool PollEvent(out StreamEvent streamEvent)
        {
            int has, kind;
            double seconds;
            Errors.Check(NativeMethods.c2g2_stream_poll_event(Handle, out has, out kind, out seconds));
            streamEvent = new StreamEvent { Kind = (StreamEventKind)kind, Seconds = seconds };
            return has != 0;
        }

        /// <summary>Every event not taken yet, oldest first.</summary>
        public List<StreamEvent> Events()
        {
            var events = new List<StreamEvent>();
            StreamEvent e;
            while (PollEvent(out e)) events.Add(e);
            return events;
        }
    }
}
