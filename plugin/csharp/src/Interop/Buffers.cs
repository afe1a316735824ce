using System;

namespace C2g2.Interop
{
    /// <summary>The ABI's "call with NULL to learn the count, then fill" protocol.</summary>
    internal static class Buffers
    {
        public delegate int Fill<T>(T[] dst, UIntPtr capacity, out UIntPtr written);

        public static T[] Copy<T>(Fill<T> fill)
        {
            UIntPtr count;
            Errors.Check(fill(null, UIntPtr.Zero, out count));
            var values = new T[checked((int)count.ToUInt64())];
            if (values.Length == 0) return values;
            UIntPtr written;
            Errors.Check(fill(values, count, out written));
            if (written.ToUInt64() < (ulong)values.Length) Array.Resize(ref values, (int)written.ToUInt64());
            return values;
        }

        public static UIntPtr Size(Array values)
        {
            return values == null ? UIntPtr.Zero : new UIntPtr((ulong)values.LongLength);
        }

        /// <summary>Refuses a caller buffer shorter than a call needs, before the library sees it.</summary>
        public static void Require(Array buffer, long length, string name)
        {
            if (buffer == null) throw new ArgumentNullException(name);
            if (buffer.LongLength < length)
                throw new ArgumentException(name + " holds " + buffer.LongLength + " values; " + length + " are needed", name);
        }
    }
}
