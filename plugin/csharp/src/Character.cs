using System;
using C2g2.Interop;

namespace C2g2
{
    /// <summary>Whether retargeting places the hands by the gesture's positions relative to the shoulders (c2g2_retarget_options.proportions).</summary>
    public enum Proportions
    {
        /// <summary>Only where the character's arms are short for its shoulders (the usual game character).</summary>
        Auto = 0,
        /// <summary>Bone directions only.</summary>
        Off = 1,
        /// <summary>Always.</summary>
        On = 2,
    }

    /// <summary>A rigged glTF humanoid, or the built-in mannequin: its document, skeleton and clips. Immutable; shareable.</summary>
    public sealed class Character : NativeObject<CharacterHandle>
    {
        Character(CharacterHandle handle) : base(handle)
        {
        }

        /// <summary>A .glb or .gltf file. allowOutsideUris: a .gltf's buffer and image URIs may name files outside its folder.</summary>
        public static Character Load(string path, bool allowOutsideUris = false)
        {
            Library.EnsureCompatible();
            var options = NativeCharacterLoadOptions.Create();
            options.AllowOutsideUris = allowOutsideUris ? 1 : 0;
            CharacterHandle h;
            Errors.Check(NativeMethods.c2g2_character_load_file_with_options(Utf8.ToNative(path), ref options, out h));
            return new Character(h);
        }

        /// <summary>A .glb in memory (copied); label names it in messages.</summary>
        public static Character FromGlb(byte[] glb, string label = null)
        {
            Library.EnsureCompatible();
            if (glb == null) throw new ArgumentNullException("glb");
            CharacterHandle h;
            Errors.Check(NativeMethods.c2g2_character_load_glb(glb, Buffers.Size(glb), Utf8.ToNative(label), out h));
            return new Character(h);
        }

        /// <summary>The built-in 1.75 m mannequin (VRM 1.0 joint names, T-pose, metres, y up, facing +z).</summary>
        public static Character Mannequin(bool withMesh = true)
        {
            Library.EnsureCompatible();
            CharacterHandle h;
            Errors.Check(NativeMethods.c2g2_character_create_mannequin(withMesh ? 1 : 0, out h));
            return new Character(h);
        }

        public int JointCount => Get((out int v) => NativeMethods.c2g2_character_joint_count(Handle, out v));

        public string JointName(int joint)
        {
            return GetString((out IntPtr v) => NativeMethods.c2g2_character_joint_name(Handle, joint, out v));
        }

        /// <summary>The joints' names, in the character's order (parents first).</summary>
        public string[] JointNames()
        {
            var names = new string[JointCount];
            for (int i = 0; i < names.Length; ++i) names[i] = JointName(i);
            return names;
        }

        /// <summary>The parent joint, -1 for a root.</summary>
        public int JointParent(int joint)
        {
            return Get((out int v) => NativeMethods.c2g2_character_joint_parent(Handle, joint, out v));
        }

        /// <summary>The parent of every joint (-1 for a root).</summary>
        public int[] JointParents()
        {
            var parents = new int[JointCount];
            for (int i = 0; i < parents.Length; ++i) parents[i] = JointParent(i);
            return parents;
        }

        /// <summary>The joint of that name; C2g2Exception naming it when the skeleton has none.</summary>
        public int FindJoint(string name)
        {
            return Get((out int v) => NativeMethods.c2g2_character_find_joint(Handle, Utf8.ToNative(name), out v));
        }

        /// <summary>The character's own document (mesh, skin, textures) as .glb bytes.</summary>
        public byte[] EncodeGlb()
        {
            return Buffers.Copy<byte>((byte[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_character_encode_glb(Handle, dst, capacity, out written));
        }

        /// <summary>The animations the file already has (usable as base clips).</summary>
        public string[] ClipNames()
        {
            int count = Get((out int v) => NativeMethods.c2g2_character_clip_count(Handle, out v));
            var names = new string[count];
            for (int i = 0; i < count; ++i)
                names[i] = GetString((out IntPtr v) => NativeMethods.c2g2_character_clip_name(Handle, i, out v));
            return names;
        }

        /// <summary>
        /// The character's own bone lengths as a real-length speaker reference for
        /// Session.SetReference (map null: detected). normalize scales it to the
        /// skeleton's summed length; false keeps the character's units (metres).
        /// </summary>
        public float[] SpeakerReference(Model model, RetargetMap map = null, bool normalize = true)
        {
            if (model == null) throw new ArgumentNullException("model");
            var mapHandle = map == null ? RetargetMapHandle.Null : map.Handle;
            return Buffers.Copy<float>((float[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_character_speaker_reference(Handle, mapHandle, model.Handle, normalize ? 1 : 0, dst, capacity,
                                                               out written));
        }

        /// <summary>The capsules retargeting keeps the hands out of (ends in the rest pose).</summary>
        public NativeBodyCapsule[] BodyCapsules(RetargetMap map = null)
        {
            var mapHandle = map == null ? RetargetMapHandle.Null : map.Handle;
            return Buffers.Copy<NativeBodyCapsule>((NativeBodyCapsule[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_character_body_capsules(Handle, mapHandle, dst, capacity, out written));
        }

        /// <summary>
        /// Puts a motion on the character. map null: detected (as RetargetMap.Detect); mask
        /// "full", "upper", "arms", "hands" or "head"; baseClip a clip of the character
        /// to layer over; weight how much of the gesture to blend in, [0, 1]; bodyCorrection
        /// keeps the hands and forearms out of the body; proportions places short arms' hands
        /// by the gesture's positions relative to the shoulders.
        /// </summary>
        public Clip Retarget(Motion motion, RetargetMap map = null, string mask = "full", double weight = 1.0, string baseClip = null,
                             bool bodyCorrection = true, Proportions proportions = Proportions.Auto)
        {
            if (motion == null) throw new ArgumentNullException("motion");
            using (var options = new RetargetOptionsScope(mask, weight, baseClip, bodyCorrection, proportions))
            {
                ClipHandle h;
                Errors.Check(NativeMethods.c2g2_retarget(Handle, map == null ? RetargetMapHandle.Null : map.Handle, motion.Handle,
                                                         ref options.Native, out h));
                return new Clip(h);
            }
        }
    }

    /// <summary>c2g2_retarget_options with its strings in unmanaged memory for the length of a call.</summary>
    internal sealed class RetargetOptionsScope : IDisposable
    {
        readonly NativeUtf8 mask, baseClip;
        public NativeRetargetOptions Native;

        public RetargetOptionsScope(string mask, double weight, string baseClip, bool bodyCorrection, Proportions proportions)
        {
            this.mask = new NativeUtf8(mask);
            this.baseClip = new NativeUtf8(baseClip);
            Native = NativeRetargetOptions.Create();
            Native.Mask = this.mask.Pointer;
            Native.BaseClip = this.baseClip.Pointer;
            Native.Weight = weight;
            Native.BodyCorrection = bodyCorrection ? 1 : 0;
            Native.Proportions = (int)proportions;
        }

        public void Dispose()
        {
            mask.Dispose();
            baseClip.Dispose();
        }
    }

    /// <summary>Where the canonical humanoid's bones are in a skeleton: a preset, a map file, or detected. Immutable; shareable.</summary>
    public sealed class RetargetMap : NativeObject<RetargetMapHandle>
    {
        RetargetMap(RetargetMapHandle handle) : base(handle)
        {
        }

        /// <summary>A compiled-in preset (Library.RetargetPresets()).</summary>
        public static RetargetMap Preset(string name)
        {
            Library.EnsureCompatible();
            RetargetMapHandle h;
            Errors.Check(NativeMethods.c2g2_retarget_map_from_preset(Utf8.ToNative(name), out h));
            return new RetargetMap(h);
        }

        /// <summary>A map file (assets_schema/retarget_map.schema.json).</summary>
        public static RetargetMap Load(string path)
        {
            Library.EnsureCompatible();
            RetargetMapHandle h;
            Errors.Check(NativeMethods.c2g2_retarget_map_load_file(Utf8.ToNative(path), out h));
            return new RetargetMap(h);
        }

        public static RetargetMap FromJson(string json, string label = null)
        {
            Library.EnsureCompatible();
            var bytes = Utf8.ToNative(json);
            if (bytes == null) throw new ArgumentNullException("json");
            RetargetMapHandle h;
            Errors.Check(NativeMethods.c2g2_retarget_map_decode(bytes, new UIntPtr((uint)(bytes.Length - 1)), Utf8.ToNative(label),
                                                                out h));
            return new RetargetMap(h);
        }

        /// <summary>
        /// A map detected from the character's skeleton: its structure (hips where the
        /// legs and spine branch, arms, hands and fingers by topology and rest-pose
        /// geometry) and its joint names, which confirm or break ties.
        /// </summary>
        public static RetargetMap Detect(Character character)
        {
            if (character == null) throw new ArgumentNullException("character");
            RetargetMapHandle h;
            Errors.Check(NativeMethods.c2g2_retarget_map_detect(character.Handle, out h));
            return new RetargetMap(h);
        }

        public string Name => GetString((out IntPtr v) => NativeMethods.c2g2_retarget_map_name(Handle, out v));

        /// <summary>How sure the detection of a Detect map is, 0..1 (C2g2Exception for a preset or a file).</summary>
        public double DetectionConfidence => Get((out double v) => NativeMethods.c2g2_retarget_map_detection_confidence(Handle, out v));

        /// <summary>What detection decided and why, as JSON (assets_schema/retarget_detection.schema.json).</summary>
        public string DetectionReport()
        {
            byte[] text = Buffers.Copy<byte>((byte[] dst, UIntPtr capacity, out UIntPtr written) =>
                NativeMethods.c2g2_retarget_map_detection_report(Handle, dst, capacity, out written));
            int length = Array.IndexOf(text, (byte)0);
            return System.Text.Encoding.UTF8.GetString(text, 0, length < 0 ? text.Length : length);
        }
    }
}
