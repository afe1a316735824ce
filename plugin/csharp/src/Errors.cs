using System;
using C2g2.Interop;

namespace C2g2
{
    /// <summary>The C ABI's c2g2_status codes.</summary>
    public enum Status
    {
        Ok = 0,
        InvalidArgument = 1,
        Io = 2,
        Parse = 3,
        ModelIncompatible = 4,
        OutOfMemory = 5,
        Cancelled = 6,
        Internal = 7,
        NotReady = 8,
    }

    /// <summary>A failing library call: Status is the C status, Message the library's own (it names the argument, file or field at fault).</summary>
    public class C2g2Exception : Exception
    {
        public C2g2Exception(Status status, string message) : base(message)
        {
            Status = status;
        }

        public C2g2Exception(Status status, string message, Exception inner) : base(message, inner)
        {
            Status = status;
        }

        public Status Status { get; private set; }
    }

    /// <summary>A run stopped by Session.Cancel or by a progress callback returning true.</summary>
    public sealed class CancelledException : C2g2Exception
    {
        public CancelledException(string message, Exception inner = null) : base(Status.Cancelled, message, inner)
        {
        }
    }

    /// <summary>A live stream was asked for a pose it has not computed yet.</summary>
    public sealed class NotReadyException : C2g2Exception
    {
        public NotReadyException(string message) : base(Status.NotReady, message)
        {
        }
    }

    internal static class Errors
    {
        /// <summary>Throws for a non-zero status, with this thread's last error message (read at once, before another call can replace it).</summary>
        public static void Check(int status)
        {
            if (status != 0) throw Exception(status, null);
        }

        /// <summary>The exception for a failing status; `inner`, when a callback threw, is kept as the cause.</summary>
        public static C2g2Exception Exception(int status, Exception inner)
        {
            string message = Utf8.FromNative(NativeMethods.c2g2_last_error_message());
            if (string.IsNullOrEmpty(message)) message = Utf8.FromNative(NativeMethods.c2g2_status_string(status));
            if (inner != null) message += " (" + inner.GetType().Name + " in a callback: " + inner.Message + ")";
            switch ((Status)status)
            {
                case Status.Cancelled:
                    return new CancelledException(message, inner);
                case Status.NotReady:
                    return new NotReadyException(message);
                default:
                    return new C2g2Exception((Status)status, message, inner);
            }
        }
    }
}
