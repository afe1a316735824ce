// GestureTake: plays a generated gesture clip on a Unity character. The one
// file of the package that needs UnityEngine; the binding it uses (Runtime/Binding,
// the shared source set of plugin/csharp/src) is tested under Mono, this
// component only inside Unity.
using System;
using System.Collections.Generic;
using System.IO;
using UnityEngine;

namespace C2g2.Unity
{
    [AddComponentMenu("C2G2/Gesture Take")]
    public sealed class GestureTake : MonoBehaviour
    {
        public enum TargetKind
        {
            /// <summary>An Animator's humanoid bones, moved as the built-in mannequin moves (the avatar's rest pose must be a T-pose).</summary>
            Humanoid,
            /// <summary>Transforms named as the joints of the character file the hierarchy was imported from.</summary>
            Hierarchy,
        }

        public TargetKind target = TargetKind.Humanoid;

        [Tooltip("Humanoid: the Animator whose human bones move (default: this GameObject's).")]
        public Animator animator;

        [Tooltip("Hierarchy: the root of the imported character (default: this transform).")]
        public Transform root;

        [Tooltip("Hierarchy: the .glb or .gltf the hierarchy was imported from, absolute or relative to StreamingAssets.")]
        public string characterFile;

        [Tooltip("When set and playing, the clip follows its time, so the gestures stay on the speech.")]
        public AudioSource audioSource;

        public bool loop;
        public float speed = 1f;

        Character character;
        Clip clip;
        bool ownsClip;
        Pose pose;
        HumanoidPose humanoid;
        float[] world;
        Transform[] joints;
        int[] parents;
        Quaternion[] restInRoot;
        double time;

        /// <summary>The character a motion is retargeted onto for this target: the mannequin (Humanoid) or the character file (Hierarchy).</summary>
        public Character Character
        {
            get
            {
                if (character == null)
                    character = target == TargetKind.Humanoid ? Character.Mannequin(false) : Character.Load(ResolvePath(characterFile));
                return character;
            }
        }

        public bool IsPlaying
        {
            get { return clip != null; }
        }

        /// <summary>Retargets a generated take onto Character and plays it from the start.</summary>
        public void Play(Motion motion, string mask = "full")
        {
            Play(Character.Retarget(motion, mask: mask), true);
        }

        /// <summary>Plays a clip retargeted onto Character; owned: the component disposes it.</summary>
        public void Play(Clip gestures, bool owned)
        {
            Stop();
            clip = gestures;
            ownsClip = owned;
            pose = new Pose(clip.JointCount);
            time = 0;
            Bind();
        }

        public void Stop()
        {
            if (clip != null && ownsClip) clip.Dispose();
            clip = null;
        }

        void Bind()
        {
            var names = Character.JointNames();
            joints = new Transform[names.Length];
            parents = Character.JointParents();
            if (target == TargetKind.Humanoid)
            {
                if (animator == null) animator = GetComponent<Animator>();
                if (animator == null || !animator.isHuman) throw new InvalidOperationException("GestureTake: a humanoid Animator is needed");
                humanoid = new HumanoidPose(Character);
                world = new float[4 * names.Length];
                restInRoot = new Quaternion[names.Length];
                Quaternion toRoot = Quaternion.Inverse(animator.transform.rotation);
                for (int j = 0; j < names.Length; ++j)
                {
                    string bone = humanoid.HumanBoneNames[j];
                    if (bone == null) continue;
                    joints[j] = animator.GetBoneTransform((HumanBodyBones)Enum.Parse(typeof(HumanBodyBones), bone));
                    if (joints[j] != null) restInRoot[j] = toRoot * joints[j].rotation;
                }
            }
            else
            {
                if (root == null) root = transform;
                var byName = new Dictionary<string, Transform>();
                foreach (var t in root.GetComponentsInChildren<Transform>(true))
                    if (!byName.ContainsKey(t.name)) byName[t.name] = t;
                for (int j = 0; j < names.Length; ++j) byName.TryGetValue(names[j], out joints[j]);
            }
        }

        void LateUpdate()
        {
            if (clip == null) return;
            time = audioSource != null && audioSource.isPlaying ? audioSource.time : time + Time.deltaTime * speed;
            clip.SamplePose(time, loop ? Playback.Loop : Playback.Clamp, pose);
            if (target == TargetKind.Humanoid)
                ApplyHumanoid();
            else
                ApplyHierarchy();
        }

        void ApplyHumanoid()
        {
            humanoid.WorldRotations(pose, world, true);
            Quaternion rootRotation = animator.transform.rotation;
            for (int j = 0; j < joints.Length; ++j)
            {
                if (joints[j] == null) continue;
                var delta = new Quaternion(world[4 * j], world[4 * j + 1], world[4 * j + 2], world[4 * j + 3]);
                joints[j].rotation = rootRotation * delta * restInRoot[j];
            }
        }

        void ApplyHierarchy()
        {
            float[] r = pose.Rotations, p = pose.Translations;
            for (int j = 0; j < joints.Length; ++j)
            {
                if (joints[j] == null) continue;
                HumanoidPose.ToLeftHandedRotation(r, 4 * j);
                joints[j].localRotation = new Quaternion(r[4 * j], r[4 * j + 1], r[4 * j + 2], r[4 * j + 3]);
                if (parents[j] >= 0) continue;  // the root also moves
                HumanoidPose.ToLeftHandedPosition(p, 3 * j);
                joints[j].localPosition = new Vector3(p[3 * j], p[3 * j + 1], p[3 * j + 2]);
            }
        }

        static string ResolvePath(string path)
        {
            if (string.IsNullOrEmpty(path)) throw new InvalidOperationException("GestureTake: characterFile is not set");
            return Path.IsPathRooted(path) ? path : Path.Combine(Application.streamingAssetsPath, path);
        }

        void OnDestroy()
        {
            Stop();
            if (character != null) character.Dispose();
            character = null;
        }
    }
}
