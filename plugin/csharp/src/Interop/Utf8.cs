using System;
using System.Runtime.InteropServices;
using System.Text;

namespace C2g2.Interop
{
    /// <summary>UTF-8 strings across the C ABI (every string of the library is UTF-8, paths included).</summary>
    public static class Utf8
    {
        /// <summary>A null-terminated UTF-8 copy of <paramref name="value"/>; null stays null (a NULL pointer).</summary>
        public static byte[] ToNative(string value)
        {
            if (value == null) return null;
            if (value.IndexOf('\0') >= 0)
                throw new ArgumentException("a string passed to c2g2 contains a NUL character: \"" + value.Replace("\0", "\\0") + "\"");
            var bytes = new byte[Encoding.UTF8.GetByteCount(value) + 1];
            Encoding.UTF8.GetBytes(value, 0, value.Length, bytes, 0);
            return bytes;
        }

        /// <summary>The string at a null-terminated UTF-8 pointer the library returned; null for NULL.</summary>
        public static string FromNative(IntPtr text)
        {
            if (text == IntPtr.Zero) return null;
            int length = 0;
            while (Marshal.ReadByte(text, length) != 0) ++length;
            var bytes = new byte[length];
            Marshal.Copy(text, bytes, 0, length);
            return Encoding.UTF8.GetString(bytes);
        }
    }

    /// <summary>A null-terminated UTF-8 string in unmanaged memory, for the string fields of the option structs.</summary>
    internal sealed class NativeUtf8 : IDisposable
    {
        public NativeUtf8(string value)
        {
            var bytes = Utf8.ToNative(value);
            if (bytes == null) return;
            Pointer = Marshal.AllocHGlobal(bytes.Length);
            Marshal.Copy(bytes, 0, Pointer, bytes.Length);
        }

        public IntPtr Pointer { get; private set; }

        public void Dispose()
        {
            if (Pointer != IntPtr.Zero) Marshal.FreeHGlobal(Pointer);
            Pointer = IntPtr.Zero;
        }
    }
}
