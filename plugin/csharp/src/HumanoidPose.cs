using System;

namespace C2g2
{
    /// <summary>
    /// Engine conventions for poses of clips on the built-in mannequin, free of any
    /// engine's types (the Unity component GestureTake uses it). The mannequin's rest
    /// pose is a T-pose with identity local rotations, so a joint's world rotation
    /// in a sampled pose is its rotation away from the T-pose: applied on top of a
    /// humanoid's own T-pose rotations it moves any humanoid the same way.
    /// </summary>
    public sealed class HumanoidPose
    {
        readonly int[] parents;

        /// <param name="mannequin">Character.Mannequin(), or a character with its joint names and identity rest rotations.</param>
        public HumanoidPose(Character mannequin)
        {
            if (mannequin == null) throw new ArgumentNullException("mannequin");
            parents = mannequin.JointParents();
            var names = mannequin.JointNames();
            HumanBoneNames = new string[names.Length];
            for (int j = 0; j < names.Length; ++j) HumanBoneNames[j] = HumanBodyBoneName(names[j]);
        }

        /// <summary>Per joint: the name of Unity's HumanBodyBones member it drives, or null (end joints).</summary>
        public string[] HumanBoneNames { get; private set; }

        public int JointCount => parents.Length;

        /// <summary>
        /// Unity's HumanBodyBones name of a VRM 1.0 humanoid joint name ("leftUpperArm"
        /// gives "LeftUpperArm"); null for joints Unity's humanoid lacks. VRM 1.0 counts
        /// the thumb from its metacarpal, Unity from "ThumbProximal".
        /// </summary>
        public static string HumanBodyBoneName(string vrmName)
        {
            if (string.IsNullOrEmpty(vrmName) || vrmName.EndsWith("Tip") || vrmName.EndsWith("End")) return null;
            string name = char.ToUpperInvariant(vrmName[0]) + vrmName.Substring(1);
            if (name.EndsWith("ThumbMetacarpal")) return name.Replace("ThumbMetacarpal", "ThumbProximal");
            if (name.EndsWith("ThumbProximal")) return name.Replace("ThumbProximal", "ThumbIntermediate");
            return name;
        }

        /// <summary>
        /// World rotations (joints × 4 floats, x y z w) of a sampled pose, each joint's
        /// local rotation composed with its parents' (parents come first).
        /// leftHanded converts them to Unity's left-handed axes (glTF's x mirrored).
        /// </summary>
        public void WorldRotations(Pose pose, float[] world, bool leftHanded)
        {
            if (pose == null) throw new ArgumentNullException("pose");
            if (pose.JointCount != parents.Length)
                throw new ArgumentException("the pose has " + pose.JointCount + " joints, the mannequin " + parents.Length, "pose");
            if (world == null || world.Length < 4 * parents.Length) throw new ArgumentException("world needs 4 floats a joint", "world");
            var local = pose.Rotations;
            for (int j = 0; j < parents.Length; ++j)
            {
                int p = parents[j];
                if (p < 0)
                    Array.Copy(local, 4 * j, world, 4 * j, 4);
                else
                    Multiply(world, 4 * p, local, 4 * j, world, 4 * j);
            }
            if (leftHanded)
                for (int j = 0; j < parents.Length; ++j) ToLeftHandedRotation(world, 4 * j);
        }

        /// <summary>q[o..o+4) = a * b (Hamilton product, x y z w).</summary>
        public static void Multiply(float[] a, int ao, float[] b, int bo, float[] q, int o)
        {
            float ax = a[ao], ay = a[ao + 1], az = a[ao + 2], aw = a[ao + 3];
            float bx = b[bo], by = b[bo + 1], bz = b[bo + 2], bw = b[bo + 3];
            q[o] = aw * bx + ax * bw + ay * bz - az * by;
            q[o + 1] = aw * by - ax * bz + ay * bw + az * bx;
            q[o + 2] = aw * bz + ax * by - ay * bx + az * bw;
            q[o + 3] = aw * bw - ax * bx - ay * by - az * bz;
        }

        /// <summary>A glTF rotation (right-handed, x y z w) in Unity's left-handed axes, in place: (x, -y, -z, w).</summary>
        public static void ToLeftHandedRotation(float[] q, int o)
        {
            q[o + 1] = -q[o + 1];
            q[o + 2] = -q[o + 2];
        }

        /// <summary>A glTF position in Unity's left-handed axes, in place: (-x, y, z).</summary>
        public static void ToLeftHandedPosition(float[] v, int o)
        {
            v[o] = -v[o];
        }
    }
}
