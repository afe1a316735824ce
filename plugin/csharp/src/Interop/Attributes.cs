using System;

namespace C2g2.Interop
{
    /// <summary>
    /// Marks a static method that native code calls through a function pointer.
    /// Unity's IL2CPP and Mono's ahead-of-time compiler recognise the attribute
    /// by its name, so this one works like Unity's <c>AOT.MonoPInvokeCallbackAttribute</c>
    /// without referencing UnityEngine.
    /// </summary>
    [AttributeUsage(AttributeTargets.Method)]
    public sealed class MonoPInvokeCallbackAttribute : Attribute
    {
        public MonoPInvokeCallbackAttribute(Type delegateType)
        {
            DelegateType = delegateType;
        }

        public Type DelegateType { get; private set; }
    }

    /// <summary>
    /// Keeps a member through Unity's managed code stripping, which honours any
    /// attribute named PreserveAttribute (the handles' constructors are only
    /// called by the marshaller).
    /// </summary>
    [AttributeUsage(AttributeTargets.All, Inherited = false)]
    public sealed class PreserveAttribute : Attribute
    {
    }
}
