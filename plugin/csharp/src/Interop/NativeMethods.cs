using System;
using System.Runtime.InteropServices;

namespace C2g2.Interop
{
    /// <summary>
    /// P/Invoke declarations of the whole C ABI: c2g2/c2g2.h and c2g2/c2g2_plugin.h,
    /// one method per function under its C name. Conventions: status codes as int
    /// (0 = C2G2_OK; on failure c2g2_last_error_message on the same thread says why),
    /// handles as SafeHandles, size_t as UIntPtr, booleans as int, strings in as
    /// null-terminated UTF-8 byte arrays (Utf8.ToNative) and out as pointers the
    /// library owns (Utf8.FromNative), arrays through caller buffers with counts
    /// (null to learn the count). The *_init functions write the library's own
    /// struct size and so take raw memory; use the structs' Create() instead.
    /// AbiCheck (plugin/csharp/tests) checks every declaration against the headers.
    /// </summary>
    public static class NativeMethods
    {
#if (UNITY_IOS || UNITY_WEBGL) && !UNITY_EDITOR
        /// <summary>Statically linked into the player on iOS and WebGL.</summary>
        public const string Library = "__Internal";
#else
        /// <summary>libc2g2.so / c2g2.dll / libc2g2.dylib, found by the platform's loader.</summary>
        public const string Library = "c2g2";
#endif

        /// <summary>c2g2_log_fn: a whole message; may run on any thread that calls into the library.</summary>
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        public delegate void LogFn(int level, IntPtr message, IntPtr userData);

        /// <summary>c2g2_progress_fn: once per sampler step; non-zero cancels the run.</summary>
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        public delegate int ProgressFn(long done, long total, IntPtr userData);

        /// <summary>c2g2_stream_ready_fn: after each hop, on the computing thread.</summary>
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        public delegate void StreamReadyFn(long framesReady, IntPtr userData);

        /// <summary>c2g2_model_reader.size: bytes of the file, or -1 when it does not exist.</summary>
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        public delegate long ModelReaderSizeFn(IntPtr name, IntPtr userData);

        /// <summary>c2g2_model_reader.read: bytes read into dst (fewer only at the end), or -1.</summary>
        [UnmanagedFunctionPointer(CallingConvention.Cdecl)]
        public delegate long ModelReaderReadFn(IntPtr name, ulong offset, IntPtr dst, UIntPtr size, IntPtr userData);
        // ---- Versions and ABI --------------------------------------------------
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern IntPtr c2g2_version_string();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_version_number();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_abi_version();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_check_abi(int abiVersion, UIntPtr sizeofModelReader);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_check_struct_size(int structId, UIntPtr structSize);

        // ---- Errors and logging ------------------------------------------------
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern IntPtr c2g2_last_error_message();
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern IntPtr c2g2_status_string(int status);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_set_log_callback(LogFn callback, IntPtr userData);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_set_compute_threads(int threads);

        // ---- Models ------------------------------------------------------------
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_load_from_file([In] byte[] packDir, out ModelHandle model);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_load_from_memory([In] byte[] manifestJson, UIntPtr manifestSize, [In] byte[] weights, UIntPtr weightsSize, [In] byte[] label, out ModelHandle model);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_load_from_reader(ref NativeModelReader reader, [In] byte[] label, out ModelHandle model);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_model_destroy(IntPtr model);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_name(ModelHandle model, out IntPtr name);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_skeleton(ModelHandle model, out IntPtr skeleton);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_fps(ModelHandle model, out double fps);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_pose_dim(ModelHandle model, out int poseDim);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_seed_frame_count(ModelHandle model, out int frames);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_has_speaker_decoder(ModelHandle model, out int has);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_guidance_scale(ModelHandle model, out double scale);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_parameter_count(ModelHandle model, out long parameters);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_manifest_json(ModelHandle model, out IntPtr json);
        /// <summary>Writes the library's own sizeof(c2g2_option_limits): pass memory at least that large (NativeOptionLimits.Create does).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_option_limits_init(IntPtr limits);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_model_option_limits(ModelHandle model, ref NativeOptionLimits limits);

        // ---- Motions -----------------------------------------------------------
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_create([In] byte[] skeleton, int representation, double fps, long frames, [In] float[] dirs, UIntPtr count, out MotionHandle motion);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_read_file([In] byte[] path, out MotionHandle motion);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_decode([In] byte[] data, UIntPtr size, int format, out MotionHandle motion);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_write_file(MotionHandle motion, [In] byte[] path, int includeJoints);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_encode(MotionHandle motion, int format, [Out] byte[] dst, UIntPtr capacity, out UIntPtr written);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_motion_destroy(IntPtr motion);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_frame_count(MotionHandle motion, out long frames);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_fps(MotionHandle motion, out double fps);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_bone_count(MotionHandle motion, out int bones);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_joint_count(MotionHandle motion, out int joints);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_representation(MotionHandle motion, out int representation);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_skeleton(MotionHandle motion, out IntPtr skeleton);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_copy_dirs(MotionHandle motion, [Out] float[] dst, UIntPtr capacity, out UIntPtr written);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_copy_joint_positions(MotionHandle motion, [Out] float[] dst, UIntPtr capacity, out UIntPtr written);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_joint_parents(MotionHandle motion, [Out] int[] dst, UIntPtr capacity, out UIntPtr written);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_provenance(MotionHandle motion, [In] byte[] key, out IntPtr value);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_strokes(MotionHandle motion, [Out] double[] dst, UIntPtr capacity, out UIntPtr written);

        // ---- Sessions ----------------------------------------------------------
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_create(ModelHandle model, out SessionHandle session);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_session_destroy(IntPtr session);
        /// <summary>Writes the library's own sizeof(c2g2_run_options): pass memory at least that large (NativeRunOptions.Create does).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_run_options_init(IntPtr options);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_sampler(SessionHandle session, int sampler);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_steps(SessionHandle session, long steps);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_ddim_eta(SessionHandle session, double eta);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_guidance_scale(SessionHandle session, double scale);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_seed(SessionHandle session, ulong seed);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_as_run(SessionHandle session, int asRun);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_threads(SessionHandle session, int threads);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_fast_kernels(SessionHandle session, int enabled);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_isa(SessionHandle session, int isa);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_kernel_isa(int isa, out int kernelIsa);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_precision(SessionHandle session, int precision);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_device(SessionHandle session, int device);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_kernel_precision(int precision, out int kernelPrecision);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_seed_poses(SessionHandle session, [In] float[] dirs, UIntPtr count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_seed_poses_from_motion(SessionHandle session, MotionHandle motion);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_reference(SessionHandle session, [In] float[] boneVectors, UIntPtr count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_reference_from_motion(SessionHandle session, MotionHandle motion, long frame);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_reference_file(SessionHandle session, [In] byte[] path, long frame);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_progress_callback(SessionHandle session, ProgressFn callback, IntPtr userData);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_speech_file(SessionHandle session, [In] byte[] path);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_speech_encoded(SessionHandle session, [In] byte[] data, UIntPtr size);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_speech_samples(SessionHandle session, [In] float[] interleaved, long frames, int channels, int sampleRate);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_speech_sample_count(SessionHandle session, out long samples);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_take_frame_count(SessionHandle session, out long frames);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_generate(SessionHandle session, out MotionHandle unit, out MotionHandle real);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_inbetween(SessionHandle session, MotionHandle keep, long begin, long end, out MotionHandle unit, out MotionHandle real);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_generate_with_options(SessionHandle session, ref NativeRunOptions options, out MotionHandle unit, out MotionHandle real);
        /// <summary>IntPtr.Zero for options: the session's sticky options.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_generate_with_options(SessionHandle session, IntPtr stickyOptions, out MotionHandle unit, out MotionHandle real);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_inbetween_with_options(SessionHandle session, ref NativeRunOptions options, MotionHandle keep, long begin, long end, out MotionHandle unit, out MotionHandle real);
        /// <summary>IntPtr.Zero for options: the session's sticky options.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_inbetween_with_options(SessionHandle session, IntPtr stickyOptions, MotionHandle keep, long begin, long end, out MotionHandle unit, out MotionHandle real);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_pin(SessionHandle session, long frame, [In] float[] dirs, UIntPtr count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_pin_from_motion(SessionHandle session, long frame, MotionHandle motion, long motionFrame);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_remove_pin(SessionHandle session, long frame);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_clear_pins(SessionHandle session);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_pin_frames(SessionHandle session, [Out] long[] dst, UIntPtr capacity, out UIntPtr written);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_set_pin_radius(SessionHandle session, long frames);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_copy_speech(SessionHandle session, [Out] float[] dst, UIntPtr capacity, out UIntPtr written);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_detect_onsets([In] float[] samples, long count, int sampleRate, [Out] double[] dst, UIntPtr capacity, out UIntPtr written);
        /// <summary>Callable from any thread while the session exists.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_session_cancel(SessionHandle session);

        // ---- Live streams ------------------------------------------------------
        /// <summary>Writes the library's own sizeof(c2g2_stream_options): pass memory at least that large (NativeStreamOptions.Create does).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_stream_options_init(IntPtr options);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_create(ModelHandle model, ref NativeStreamOptions options, out StreamHandle stream);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_stream_destroy(IntPtr stream);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_push_float(StreamHandle stream, [In] float[] interleaved, long frames, int channels, int sampleRate);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_push_int16(StreamHandle stream, [In] short[] interleaved, long frames, int channels, int sampleRate);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_end_speech(StreamHandle stream);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_reset(StreamHandle stream);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_insert_keyframe(StreamHandle stream, double seconds, [In] float[] dirs, UIntPtr count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_insert_keyframe_from_motion(StreamHandle stream, double seconds, MotionHandle motion, long motionFrame);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_start_from(StreamHandle stream, [In] float[] dirs, UIntPtr count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_process(StreamHandle stream, out long framesReady);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_streams_process([In] IntPtr[] streams, UIntPtr count, out long hops);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_set_ready_callback(StreamHandle stream, StreamReadyFn callback, IntPtr userData);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_frames_ready(StreamHandle stream, out long frames);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_finished(StreamHandle stream, out int finished);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_latency_seconds(StreamHandle stream, out double seconds);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_playback_delay_seconds(StreamHandle stream, out double seconds);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_read_frame(StreamHandle stream, long frame, [Out] float[] dst, UIntPtr capacity, out UIntPtr written);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_read_time(StreamHandle stream, double seconds, [Out] float[] dst, UIntPtr capacity, out UIntPtr written);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_poll_event(StreamHandle stream, out int hasEvent, out int kind, out double seconds);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_set_reference(StreamHandle stream, [In] float[] boneVectors, UIntPtr count);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_set_reference_from_motion(StreamHandle stream, MotionHandle motion, long frame);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_set_reference_file(StreamHandle stream, [In] byte[] path, long frame);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_read_frame_real(StreamHandle stream, long frame, [Out] float[] dst, UIntPtr capacity, out UIntPtr written);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_stream_read_time_real(StreamHandle stream, double seconds, [Out] float[] dst, UIntPtr capacity, out UIntPtr written);

        // ---- Characters (c2g2_plugin.h) ----------------------------------------
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_load_file([In] byte[] path, out CharacterHandle character);
        /// <summary>Writes the library's own sizeof(c2g2_character_load_options): pass memory at least that large (NativeCharacterLoadOptions.Create does).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_character_load_options_init(IntPtr options);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_load_file_with_options([In] byte[] path, ref NativeCharacterLoadOptions options, out CharacterHandle character);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_load_glb([In] byte[] data, UIntPtr size, [In] byte[] label, out CharacterHandle character);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_create_mannequin(int withMesh, out CharacterHandle character);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_character_destroy(IntPtr character);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_joint_count(CharacterHandle character, out int joints);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_joint_name(CharacterHandle character, int joint, out IntPtr name);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_joint_parent(CharacterHandle character, int joint, out int parent);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_find_joint(CharacterHandle character, [In] byte[] name, out int joint);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_encode_glb(CharacterHandle character, [Out] byte[] dst, UIntPtr capacity, out UIntPtr written);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_clip_count(CharacterHandle character, out int clips);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_clip_name(CharacterHandle character, int clip, out IntPtr name);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_speaker_reference(CharacterHandle character, RetargetMapHandle map, ModelHandle model, int normalize, [Out] float[] dst, UIntPtr capacity, out UIntPtr written);

        // ---- Retarget maps and retargeting (c2g2_plugin.h) ---------------------
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_retarget_preset_count(out int presets);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_retarget_preset_name(int preset, out IntPtr name);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_retarget_map_from_preset([In] byte[] name, out RetargetMapHandle map);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_retarget_map_load_file([In] byte[] path, out RetargetMapHandle map);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_retarget_map_decode([In] byte[] json, UIntPtr size, [In] byte[] label, out RetargetMapHandle map);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_retarget_map_detect(CharacterHandle character, out RetargetMapHandle map);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_retarget_map_destroy(IntPtr map);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_retarget_map_name(RetargetMapHandle map, out IntPtr name);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_retarget_map_detection_confidence(RetargetMapHandle map, out double confidence);
        /// <summary>NUL-terminated JSON; *written includes the NUL.</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_retarget_map_detection_report(RetargetMapHandle map, [Out] byte[] dst, UIntPtr capacity, out UIntPtr written);
        /// <summary>Writes the library's own sizeof(c2g2_retarget_options): pass memory at least that large (NativeRetargetOptions.Create does).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_retarget_options_init(IntPtr options);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_retarget(CharacterHandle character, RetargetMapHandle map, MotionHandle motion, ref NativeRetargetOptions options, out ClipHandle clip);

        // ---- Clips and export (c2g2_plugin.h) ----------------------------------
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_clip_destroy(IntPtr clip);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_clip_frame_count(ClipHandle clip, out long frames);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_clip_fps(ClipHandle clip, out double fps);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_clip_duration(ClipHandle clip, out double seconds);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_clip_joint_count(ClipHandle clip, out int joints);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_clip_report(ClipHandle clip, out IntPtr text);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_clip_sample_pose(ClipHandle clip, double timeSeconds, int playback, [Out] float[] rotations, UIntPtr rotationsCapacity, [Out] float[] translations, UIntPtr translationsCapacity);
        /// <summary>Writes the library's own sizeof(c2g2_export_options): pass memory at least that large (NativeExportOptions.Create does).</summary>
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_export_options_init(IntPtr options);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_clip_export_file(ClipHandle clip, [In] byte[] path, ref NativeExportOptions options);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_clip_encode_glb(ClipHandle clip, ref NativeExportOptions options, [Out] byte[] dst, UIntPtr capacity, out UIntPtr written);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_clip_export_preview_png(ClipHandle clip, [In] byte[] path, [In] long[] frames, UIntPtr frameCount);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_motion_export_ted_bvh(MotionHandle motion, [In] byte[] path);

        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_character_body_capsules(CharacterHandle character, RetargetMapHandle map, [Out] NativeBodyCapsule[] capsules, UIntPtr capacity, out UIntPtr written);

        // ---- Live poses (c2g2_plugin.h) ----------------------------------------
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_pose_retargeter_create(CharacterHandle character, RetargetMapHandle map, ref NativeRetargetOptions options, out PoseRetargeterHandle retargeter);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern void c2g2_pose_retargeter_destroy(IntPtr retargeter);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_pose_retargeter_joint_count(PoseRetargeterHandle retargeter, out int joints);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_pose_retargeter_apply(PoseRetargeterHandle retargeter, [In] float[] unitDirs, UIntPtr count, [Out] float[] rotations, UIntPtr rotationsCapacity, [Out] float[] translations, UIntPtr translationsCapacity);
        [DllImport(Library, CallingConvention = CallingConvention.Cdecl)]
        public static extern int c2g2_pose_retargeter_capture(PoseRetargeterHandle retargeter, [In] float[] rotations, UIntPtr rotationsCount, [Out] float[] unitDirs, UIntPtr count);
    }
}
