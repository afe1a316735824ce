using System;
using System.Runtime.InteropServices;

namespace C2g2.Interop
{
    /// <summary>
    /// Owns one library object; disposing it (or the finaliser) calls its
    /// c2g2_*_destroy once. The marshaller keeps a handle alive during every
    /// call that takes it, so disposing on another thread never frees an
    /// object mid-call.
    /// </summary>
    public abstract class C2g2SafeHandle : SafeHandle
    {
        CallbackState callbacks;
        GCHandle callbacksHandle;

        protected C2g2SafeHandle() : base(IntPtr.Zero, true)
        {
        }

        public override bool IsInvalid => handle == IntPtr.Zero;

        /// <summary>The object's c2g2_*_destroy.</summary>
        protected abstract void Destroy(IntPtr pointer);

        protected sealed override bool ReleaseHandle()
        {
            Destroy(handle);
            // The native object is gone, so no callback can run any more: only now
            // may the user data the callbacks were given be freed.
            if (callbacksHandle.IsAllocated) callbacksHandle.Free();
            return true;
        }

        /// <summary>
        /// The managed state this object's callbacks reach through their user data, and
        /// that user data: a weak GCHandle, freed when the native object is destroyed.
        /// </summary>
        internal CallbackState Callbacks(out IntPtr userData)
        {
            lock (this)
            {
                if (callbacks == null)
                {
                    callbacks = new CallbackState();
                    callbacksHandle = GCHandle.Alloc(callbacks, GCHandleType.Weak);
                }
                userData = GCHandle.ToIntPtr(callbacksHandle);
                return callbacks;
            }
        }
    }

    /// <summary>What a callback trampoline finds through its user data.</summary>
    internal sealed class CallbackState
    {
        public volatile Delegate Callback;
        public Exception Error;

        /// <summary>The state behind a callback's user data; null once its owner was collected.</summary>
        public static CallbackState From(IntPtr userData)
        {
            return userData == IntPtr.Zero ? null : GCHandle.FromIntPtr(userData).Target as CallbackState;
        }
    }

    public sealed class ModelHandle : C2g2SafeHandle
    {
        [Preserve] public ModelHandle() { }
        protected override void Destroy(IntPtr pointer) { NativeMethods.c2g2_model_destroy(pointer); }
    }

    public sealed class SessionHandle : C2g2SafeHandle
    {
        [Preserve] public SessionHandle() { }
        protected override void Destroy(IntPtr pointer) { NativeMethods.c2g2_session_destroy(pointer); }
    }

    public sealed class MotionHandle : C2g2SafeHandle
    {
        [Preserve] public MotionHandle() { }
        protected override void Destroy(IntPtr pointer) { NativeMethods.c2g2_motion_destroy(pointer); }
    }

    public sealed class StreamHandle : C2g2SafeHandle
    {
        [Preserve] public StreamHandle() { }
        protected override void Destroy(IntPtr pointer) { NativeMethods.c2g2_stream_destroy(pointer); }
    }

    public sealed class CharacterHandle : C2g2SafeHandle
    {
        [Preserve] public CharacterHandle() { }
        protected override void Destroy(IntPtr pointer) { NativeMethods.c2g2_character_destroy(pointer); }
    }

    public sealed class RetargetMapHandle : C2g2SafeHandle
    {
        internal static readonly RetargetMapHandle Null = new RetargetMapHandle();
        [Preserve] public RetargetMapHandle() { }
        protected override void Destroy(IntPtr pointer) { NativeMethods.c2g2_retarget_map_destroy(pointer); }
    }

    public sealed class ClipHandle : C2g2SafeHandle
    {
        [Preserve] public ClipHandle() { }
        protected override void Destroy(IntPtr pointer) { NativeMethods.c2g2_clip_destroy(pointer); }
    }

    public sealed class PoseRetargeterHandle : C2g2SafeHandle
    {
        [Preserve] public PoseRetargeterHandle() { }
        protected override void Destroy(IntPtr pointer) { NativeMethods.c2g2_pose_retargeter_destroy(pointer); }
    }
}
