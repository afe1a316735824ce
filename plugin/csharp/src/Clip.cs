using System;
using C2g2.Interop;

namespace C2g2
{
    public enum Playback
    {
        /// <summary>Before 0: the first frame; after the end: the last.</summary>
        Clamp = 0,
        /// <summary>Time wraps over the duration.</summary>
        Loop = 1,
    }

    /// <summary>
    /// A character's local pose: Rotations holds joints × 4 floats (x, y, z, w,
    /// glTF's order and handedness), Translations joints × 3 in the character's
    /// units, joints in the character's order.
    /// </summary>
    public sealed class Pose
    {
        public Pose(int joints)
        {
            Rotations = new float[4 * joints];
            Translations = new float[3 * joints];
        }

        public float[] Rotations { get; private set; }
        public float[] Translations { get; private set; }

        public int JointCount => Rotations.Length / 4;
    }

    /// <summary>A motion retargeted onto a character: sample it at any time, or export it. Immutable; shareable.</summary>
    public sealed class Clip : NativeObject<ClipHandle>
    {
        readonly int joints;

        internal Clip(ClipHandle handle) : base(handle)
        {
            joints = Get((out int v) => NativeMethods.c2g2_clip_joint_count(handle, out v));
        }

        public long FrameCount => Get((out long v) => NativeMethods.c2g2_clip_frame_count(Handle, out v));

        public double Fps => Get((out double v) => NativeMethods.c2g2_clip_fps(Handle, out v));

        /// <summary>Time of the last frame, (frames - 1) / fps, as in the exported glTF.</summary>
        public double Duration => Get((out double v) => NativeMethods.c2g2_clip_duration(Handle, out v));

        public int JointCount => joints;

        /// <summary>What the map matched, missed and noted, one item a line.</summary>
        public string Report => GetString((out IntPtr v) => NativeMethods.c2g2_clip_report(Handle, out v));

        /// <summary>The local pose at <paramref name="seconds"/> (slerp between frames).</summary>
        public Pose SamplePose(double seconds, Playback playback = Playback.Clamp)
        {
            var pose = new Pose(joints);
            SamplePose(seconds, playback, pose);
            return pose;
        }

        /// <summary>Into an existing pose, without allocating (for a game's update loop).</summary>
        public void SamplePose(double seconds, Playback playback, Pose pose)
        {
            SamplePose(seconds, playback, pose.Rotations, pose.Translations);
        }

        /// <summary>Into caller arrays: rotations of 4 × joints floats; translations of 3 × joints floats, or null.</summary>
        public void SamplePose(double seconds, Playback playback, float[] rotations, float[] translations)
        {
            Buffers.Require(rotations, 4L * joints, "rotations");
            if (translations != null) Buffers.Require(translations, 3L * joints, "translations");
            Errors.Check(NativeMethods.c2g2_clip_sample_pose(Handle, seconds, (int)playback, rotations, Buffers.Size(rotations),
                                                             translations, Buffers.Size(translations)));
        }

        /// <summary>.glb / .gltf (the character with the clip as a new animation) or .bvh, by extension, written atomically.</summary>
        public void Export(string path, string animationName = null)
        {
            using (var name = new NativeUtf8(animationName))
            {
                var options = ExportOptions(name);
                Errors.Check(NativeMethods.c2g2_clip_export_file(Handle, Utf8.ToNative(path), ref options));
            }
        }

        /// <summary>The animated character as .glb bytes.</summary>
        public byte[] EncodeGlb(string animationName = null)
        {
            using (var name = new NativeUtf8(animationName))
            {
                var options = ExportOptions(name);
                return Buffers.Copy<byte>((byte[] dst, UIntPtr capacity, out UIntPtr written) =>
                    NativeMethods.c2g2_clip_encode_glb(Handle, ref options, dst, capacity, out written));
            }
        }

        static NativeExportOptions ExportOptions(NativeUtf8 animationName)
        {
            var options = NativeExportOptions.Create();
            options.AnimationName = animationName.Pointer;
            return options;
        }

        /// <summary>A PNG of the retargeted skeleton, one tile per frame; null: four frames spread over the take.</summary>
        public void ExportPreview(string path, long[] frames = null)
        {
            Errors.Check(NativeMethods.c2g2_clip_export_preview_png(Handle, Utf8.ToNative(path), frames, Buffers.Size(frames)));
        }
    }

    /// <summary>
    /// Puts one pose at a time on a character, as a game does with each pose it reads
    /// from a live stream. One per thread: it keeps the last pose, so rotations stay
    /// in the same hemisphere from pose to pose.
    /// </summary>
    public sealed class PoseRetargeter : NativeObject<PoseRetargeterHandle>
    {
        readonly int joints;

        public PoseRetargeter(Character character, RetargetMap map = null, string mask = "full", double weight = 1.0,
                              string baseClip = null, bool bodyCorrection = true, Proportions proportions = Proportions.Auto)
            : base(Create(character, map, mask, weight, baseClip, bodyCorrection, proportions))
        {
            joints = Get((out int v) => NativeMethods.c2g2_pose_retargeter_joint_count(Handle, out v));
        }

        static PoseRetargeterHandle Create(Character character, RetargetMap map, string mask, double weight, string baseClip,
                                           bool bodyCorrection, Proportions proportions)
        {
            if (character == null) throw new ArgumentNullException("character");
            using (var options = new RetargetOptionsScope(mask, weight, baseClip, bodyCorrection, proportions))
            {
                PoseRetargeterHandle h;
                Errors.Check(NativeMethods.c2g2_pose_retargeter_create(character.Handle, map == null ? RetargetMapHandle.Null : map.Handle,
                                                                       ref options.Native, out h));
                return h;
            }
        }

        public int JointCount => joints;

        /// <summary>The character's local pose for one pose of unit direction vectors (GestureStream.ReadTime).</summary>
        public Pose Apply(float[] unitDirs)
        {
            var pose = new Pose(joints);
            Apply(unitDirs, pose);
            return pose;
        }

        public void Apply(float[] unitDirs, Pose pose)
        {
            if (unitDirs == null) throw new ArgumentNullException("unitDirs");
            Buffers.Require(pose.Rotations, 4L * joints, "pose");
            Errors.Check(NativeMethods.c2g2_pose_retargeter_apply(Handle, unitDirs, Buffers.Size(unitDirs), pose.Rotations,
                                                                  Buffers.Size(pose.Rotations), pose.Translations,
                                                                  Buffers.Size(pose.Translations)));
        }

        /// <summary>The inverse of Apply: a pose of the character (its local rotations, x, y, z, w per joint) as
        /// poseDim unit direction vectors (Model.PoseDim) that retarget back onto it, e.g. for Session.SetPin.</summary>
        public float[] Capture(float[] rotations, int poseDim = 126)
        {
            if (rotations == null) throw new ArgumentNullException("rotations");
            var dirs = new float[poseDim];
            Errors.Check(NativeMethods.c2g2_pose_retargeter_capture(Handle, rotations, Buffers.Size(rotations), dirs,
                                                                    Buffers.Size(dirs)));
            return dirs;
        }
    }
}
