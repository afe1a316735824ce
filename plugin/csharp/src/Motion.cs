using System;
using C2g2.Interop;

namespace C2g2
{
    public enum Representation
    {
        /// <summary>Unit direction vectors.</summary>
        Unit = 0,
        /// <summary>Real-length bone vectors (the speaker-related decoder).</summary>
        RealLength = 1,
    }

    public enum MotionFormat
    {
        /// <summary>Self-describing text.</summary>
        Json = 0,
        /// <summary>Compact binary, for long clips.</summary>
        C2m = 1,
    }

    /// <summary>A gesture clip of the TED skeleton: frames × bones × 3 direction vectors. Immutable; shareable.</summary>
    public sealed class Motion : NativeObject<MotionHandle>
    {
        internal Motion(MotionHandle handle) : base(handle)
        {
        }

        /// <summary>From frames × pose_dim floats (frames × bones × xyz, row-major), copied.</summary>
        public static Motion Create(string skeleton, float[] dirs, long frames, Representation representation = Representation.Unit,
                                    double fps = 15.0)
        {
            Library.EnsureCompatible();
            if (dirs == null) throw new ArgumentNullException("dirs");
            MotionHandle h;
            Errors.Check(NativeMethods.c2g2_motion_create(Utf8.ToNative(skeleton), (int)representation, fps, frames, dirs,
                                                          Buffers.Size(dirs), out h));
            return new Motion(h);
        }

        /// <summary>A .json or .c2m file, by extension.</summary>
        public static Motion Read(string path)
        {
            Library.EnsureCompatible();
            MotionHandle h;
            Errors.Check(NativeMethods.c2g2_motion_read_file(Utf8.ToNative(path), out h));
            return new Motion(h);
        }

        public static Motion Decode(byte[] data, MotionFormat format = MotionFormat.Json)
        {
            Library.EnsureCompatible();
            if (data == null) throw new ArgumentNullException("data");
            MotionHandle h;
            Errors.Check(NativeMethods.c2g2_motion_decode(data, Buffers.Size(data), (int)format, out h));
            return new Motion(h);
        }

        /// <summary>A .json or .c2m file by extension, written atomically; includeJoints (JSON only) also stores joint positions.</summary>
        public void Write(string path, bool includeJoints = false)
        {
            Errors.Check(NativeMethods.c2g2_motion_write_file(Handle, Utf8.ToNative(path), includeJoints ? 1 : 0));
        }

        public byte[] Encode(MotionFormat format = MotionFormat.Json)
        {
            return Buffers.Copy<byte>((byte[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_motion_encode(Handle, (int)format, dst, capacity, out written));
        }

        /// <summary>The generated TED skeleton itself as BVH (no character).</summary>
        public void ExportTedBvh(string path)
        {
            Errors.Check(NativeMethods.c2g2_motion_export_ted_bvh(Handle, Utf8.ToNative(path)));
        }

        public long FrameCount => Get((out long v) => NativeMethods.c2g2_motion_frame_count(Handle, out v));

        public double Fps => Get((out double v) => NativeMethods.c2g2_motion_fps(Handle, out v));

        public int BoneCount => Get((out int v) => NativeMethods.c2g2_motion_bone_count(Handle, out v));

        public int JointCount => Get((out int v) => NativeMethods.c2g2_motion_joint_count(Handle, out v));

        public Representation Representation => (Representation)Get((out int v) => NativeMethods.c2g2_motion_representation(Handle, out v));

        public string Skeleton => GetString((out IntPtr v) => NativeMethods.c2g2_motion_skeleton(Handle, out v));

        /// <summary>frames × bones × 3 floats.</summary>
        public float[] Dirs()
        {
            return Buffers.Copy<float>((float[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_motion_copy_dirs(Handle, dst, capacity, out written));
        }

        /// <summary>frames × joints × 3 floats: joint positions by the representation's rule.</summary>
        public float[] JointPositions()
        {
            return Buffers.Copy<float>((float[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_motion_copy_joint_positions(Handle, dst, capacity, out written));
        }

        /// <summary>The parent of each joint (-1 for the root), in the order of JointPositions.</summary>
        public int[] JointParents()
        {
            return Buffers.Copy<int>((int[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_motion_joint_parents(Handle, dst, capacity, out written));
        }

        /// <summary>A provenance entry ("sampler", "seed", "model", ...); C2g2Exception naming the key when absent.</summary>
        public string Provenance(string key)
        {
            return GetString((out IntPtr v) => NativeMethods.c2g2_motion_provenance(Handle, Utf8.ToNative(key), out v));
        }

        /// <summary>Gesture strokes in seconds (the BC metric's motion beats); unit-direction motions only.</summary>
        public double[] Strokes()
        {
            return Buffers.Copy<double>((double[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_motion_strokes(Handle, dst, capacity, out written));
        }
    }
}
