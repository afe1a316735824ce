using System;
using C2g2.Interop;

namespace C2g2
{
    /// <summary>
    /// A library object owned through its SafeHandle: Dispose (or the garbage
    /// collector) destroys it once; using it afterwards throws ObjectDisposedException.
    /// Objects may be disposed in any order (a session keeps its model alive in the
    /// library, a clip its character).
    /// </summary>
    public abstract class NativeObject<THandle> : IDisposable where THandle : C2g2SafeHandle
    {
        readonly THandle handle;

        internal delegate int Getter<T>(out T value);

        protected NativeObject(THandle handle)
        {
            this.handle = handle;
        }

        /// <summary>The SafeHandle, for calls through NativeMethods.</summary>
        public THandle Handle
        {
            get
            {
                if (handle.IsClosed) throw new ObjectDisposedException(GetType().Name, GetType().Name + " is disposed");
                return handle;
            }
        }

        public bool IsDisposed => handle.IsClosed;

        public void Dispose()
        {
            handle.Dispose();
        }

        internal static T Get<T>(Getter<T> getter)
        {
            T value;
            Errors.Check(getter(out value));
            return value;
        }

        internal static string GetString(Getter<IntPtr> getter)
        {
            return Utf8.FromNative(Get(getter));
        }
    }
}
