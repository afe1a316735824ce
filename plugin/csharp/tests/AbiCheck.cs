// AbiCheck: the C# binding against the C headers, without loading the library.
//   mono AbiCheck.exe STRUCT_LAYOUT_PROGRAM C2G2_H C2G2_PLUGIN_H
// * Every public struct: its size, and each field's name, offset and size, as
//   Marshal.SizeOf / Marshal.OffsetOf give them, equal what the C compiler gives
//   (STRUCT_LAYOUT_PROGRAM, tests/csharp/struct_layout.c, prints them), and the
//   fields are those the headers declare, in order.
// * Every C2G2_API function of the headers has a P/Invoke declaration in
//   NativeMethods with its arguments (count and kind: each integer or floating
//   type of its C size, pointers as pointers) and return kind, and NativeMethods
//   declares nothing else.
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Runtime.InteropServices;
using System.Text;
using System.Text.RegularExpressions;
using C2g2.Interop;

namespace C2g2.Tests
{
    internal static class AbiCheck
    {
        sealed class CStruct
        {
            public long Size;
            public readonly List<KeyValuePair<string, long[]>> Fields = new List<KeyValuePair<string, long[]>>();  // name, {offset, size}
        }

        static int Main(string[] args)
        {
            if (args.Length != 3)
            {
                Console.Error.WriteLine("usage: AbiCheck STRUCT_LAYOUT_PROGRAM C2G2_H C2G2_PLUGIN_H");
                return 2;
            }
            var t = new TestHarness();
            var layout = ReadLayout(args[0]);
            string code = HeaderCode(File.ReadAllText(args[1])) + "\n" + HeaderCode(File.ReadAllText(args[2]));
            var headerStructs = StructFields(code);
            var headerFunctions = ExportedFunctions(code);

            t.Run("the header parser reads the headers", () =>
            {
                t.Equal("pointer()", Describe(headerFunctions, "version_string"), "c2g2_version_string");
                t.Equal("void(pointer)", Describe(headerFunctions, "model_destroy"), "c2g2_model_destroy");
                t.Equal("int32(pointer pointer pointer int64 int64 pointer pointer)",
                        Describe(headerFunctions, "session_inbetween_with_options"), "c2g2_session_inbetween_with_options");
                t.Equal("void(pointer pointer)", Describe(headerFunctions, "set_log_callback"), "c2g2_set_log_callback");
                t.Equal("int32(pointer double int32 pointer size pointer size)", Describe(headerFunctions, "clip_sample_pose"),
                        "c2g2_clip_sample_pose");
                t.Equal("int32(pointer uint64)", Describe(headerFunctions, "session_set_seed"), "c2g2_session_set_seed");
                t.Check(headerFunctions.Count > 100, "only " + headerFunctions.Count + " functions read");
                t.Check(!headerFunctions.ContainsKey("check_abi_structs_"), "the static inline helpers are no exports");
                t.Equal("struct_size reserved user_data size read", string.Join(" ", headerStructs["c2g2_model_reader"]),
                        "c2g2_model_reader's fields");
            });

            t.Run("the layout program lists every struct of the headers with its fields", () =>
            {
                t.Equal(string.Join(" ", headerStructs.Keys.OrderBy(k => k, StringComparer.Ordinal)),
                        string.Join(" ", layout.Keys.OrderBy(k => k, StringComparer.Ordinal)), "structs");
                foreach (var s in headerStructs)
                    if (layout.ContainsKey(s.Key))
                        t.Equal(string.Join(" ", s.Value), string.Join(" ", layout[s.Key].Fields.Select(f => f.Key)), s.Key);
            });

            foreach (var entry in layout)
            {
                string cName = entry.Key;
                CStruct c = entry.Value;
                t.Run(cName + " has the C layout", () =>
                {
                    string csName = "Native" + Pascal(cName.Substring("c2g2_".Length));
                    Type type = typeof(NativeMethods).Assembly.GetType("C2g2.Interop." + csName);
                    if (type == null)
                    {
                        t.Fail("no struct C2g2.Interop." + csName);
                        return;
                    }
                    t.Check(type.IsLayoutSequential, csName + " is not LayoutKind.Sequential");
                    t.Equal(c.Size, (long)Marshal.SizeOf(type), csName + " size");
                    FieldInfo[] fields = type.GetFields(BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic);
                    t.Equal(string.Join(" ", c.Fields.Select(f => Pascal(f.Key))), string.Join(" ", fields.Select(f => f.Name)),
                            csName + " fields");
                    foreach (var field in c.Fields)
                    {
                        FieldInfo f = type.GetField(Pascal(field.Key));
                        if (f == null) continue;
                        t.Equal(field.Value[0], (long)Marshal.OffsetOf(type, f.Name), csName + "." + f.Name + " offset");
                        t.Equal(field.Value[1], (long)Marshal.SizeOf(f.FieldType), csName + "." + f.Name + " size");
                    }
                });
            }

            t.Run("NativeMethods declares every C2G2_API function with its arguments", () =>
            {
                var declared = new Dictionary<string, List<MethodInfo>>();
                foreach (MethodInfo m in typeof(NativeMethods).GetMethods(BindingFlags.Static | BindingFlags.Public | BindingFlags.NonPublic))
                {
                    var import = (DllImportAttribute)Attribute.GetCustomAttribute(m, typeof(DllImportAttribute));
                    if (import == null) continue;
                    string entry = string.IsNullOrEmpty(import.EntryPoint) ? m.Name : import.EntryPoint;
                    t.Equal(NativeMethods.Library, import.Value, m.Name + "'s library");
                    t.Equal(CallingConvention.Cdecl, import.CallingConvention, m.Name + "'s calling convention");
                    if (!entry.StartsWith("c2g2_"))
                    {
                        t.Fail(entry + ": not a c2g2_ function");
                        continue;
                    }
                    string name = entry.Substring("c2g2_".Length);
                    if (!declared.ContainsKey(name)) declared[name] = new List<MethodInfo>();
                    declared[name].Add(m);
                }
                foreach (var f in headerFunctions)
                {
                    if (!declared.ContainsKey(f.Key))
                    {
                        t.Fail("c2g2_" + f.Key + ": declared in the headers, missing from NativeMethods");
                        continue;
                    }
                    foreach (MethodInfo m in declared[f.Key])
                        t.Equal(f.Value, Kind(m.ReturnType) + "(" + string.Join(" ", m.GetParameters().Select(p => Kind(p.ParameterType))) + ")",
                                "c2g2_" + f.Key);
                }
                foreach (string name in declared.Keys)
                    if (!headerFunctions.ContainsKey(name)) t.Fail("c2g2_" + name + ": in NativeMethods, not declared in the headers");
            });
            return t.Finish();
        }

        static string Describe(Dictionary<string, string> functions, string name)
        {
            string f;
            return functions.TryGetValue(name, out f) ? f : "missing";
        }

        static readonly Dictionary<string, string> CKinds = new Dictionary<string, string>
        {
            { "void", "void" }, { "c2g2_status", "int32" }, { "int32_t", "int32" }, { "uint32_t", "uint32" }, { "int64_t", "int64" },
            { "uint64_t", "uint64" }, { "size_t", "size" }, { "double", "double" }, { "float", "float" },
        };

        /// <summary>How a C type crosses the ABI: "pointer" (any pointer or callback), or its integer or floating kind.</summary>
        static string Kind(string cType)
        {
            string type = Regex.Replace(cType, @"\bconst\b", " ").Trim();
            if (type.Contains("*") || type.EndsWith("_fn")) return "pointer";
            string kind;
            if (!CKinds.TryGetValue(type, out kind)) throw new Exception("no kind for the C type " + cType);
            return kind;
        }

        static readonly Dictionary<Type, string> CsKinds = new Dictionary<Type, string>
        {
            { typeof(void), "void" }, { typeof(int), "int32" }, { typeof(uint), "uint32" }, { typeof(long), "int64" },
            { typeof(ulong), "uint64" }, { typeof(UIntPtr), "size" }, { typeof(double), "double" }, { typeof(float), "float" },
        };

        /// <summary>The same for a P/Invoke parameter: ref, out, arrays, IntPtr, SafeHandles and delegates are pointers.</summary>
        static string Kind(Type type)
        {
            if (type.IsByRef || type.IsArray || type == typeof(IntPtr) || typeof(SafeHandle).IsAssignableFrom(type) ||
                typeof(Delegate).IsAssignableFrom(type))
                return "pointer";
            string kind;
            return CsKinds.TryGetValue(type, out kind) ? kind : type.Name;
        }

        /// <summary>snake_case to PascalCase: "allow_outside_uris" gives "AllowOutsideUris".</summary>
        static string Pascal(string snake)
        {
            var sb = new StringBuilder();
            foreach (string part in snake.Split('_'))
                if (part.Length > 0) sb.Append(char.ToUpperInvariant(part[0])).Append(part.Substring(1));
            return sb.ToString();
        }

        static Dictionary<string, CStruct> ReadLayout(string program)
        {
            var info = new ProcessStartInfo(program) { UseShellExecute = false, RedirectStandardOutput = true };
            string output;
            using (var p = Process.Start(info))
            {
                output = p.StandardOutput.ReadToEnd();
                p.WaitForExit();
                if (p.ExitCode != 0) throw new Exception(program + " exited with " + p.ExitCode);
            }
            var structs = new Dictionary<string, CStruct>();
            foreach (string line in output.Split('\n'))
            {
                string[] w = line.Trim().Split(' ');
                if (w[0] == "struct") structs[w[1]] = new CStruct { Size = long.Parse(w[2]) };
                else if (w[0] == "field")
                    structs[w[1]].Fields.Add(new KeyValuePair<string, long[]>(w[2], new[] { long.Parse(w[3]), long.Parse(w[4]) }));
            }
            return structs;
        }

        /// <summary>A header without comments and preprocessor lines.</summary>
        static string HeaderCode(string text)
        {
            text = Regex.Replace(text, @"/\*.*?\*/", " ", RegexOptions.Singleline);
            text = Regex.Replace(text, @"//[^\n]*", " ");
            return string.Join("\n", text.Split('\n').Where(line => !line.TrimStart().StartsWith("#")));
        }

        /// <summary>{name without c2g2_: "RETURN(ARG ARG ...)" by kind} of the C2G2_API declarations.</summary>
        static Dictionary<string, string> ExportedFunctions(string code)
        {
            var functions = new Dictionary<string, string>();
            foreach (Match match in Regex.Matches(code, @"\bC2G2_API\b([^;{]*);"))
            {
                Match head = Regex.Match(match.Groups[1].Value, @"^\s*(.*?)\bc2g2_(\w+)\s*\((.*)\)\s*$", RegexOptions.Singleline);
                if (!head.Success) throw new Exception("cannot read the declaration " + match.Groups[1].Value.Trim());
                List<string> args = SplitTopLevel(head.Groups[3].Value);
                if (args.Count == 1 && args[0] == "void") args.Clear();
                // Each argument's type: its text less the trailing parameter name.
                var kinds = args.Select(a => Kind(Regex.Replace(a, @"\w+\s*$", "")));
                functions[head.Groups[2].Value] = Kind(head.Groups[1].Value) + "(" + string.Join(" ", kinds) + ")";
            }
            return functions;
        }

        static List<string> SplitTopLevel(string parameters)
        {
            var parts = new List<string>();
            int depth = 0;
            var current = new StringBuilder();
            foreach (char ch in parameters)
            {
                if (ch == ',' && depth == 0)
                {
                    parts.Add(current.ToString().Trim());
                    current.Clear();
                    continue;
                }
                if (ch == '(') ++depth;
                if (ch == ')') --depth;
                current.Append(ch);
            }
            parts.Add(current.ToString().Trim());
            return parts.Where(p => p.Length > 0).ToList();
        }

        /// <summary>{struct name: field names in order} of the typedef'd structs with a body.</summary>
        static Dictionary<string, List<string>> StructFields(string code)
        {
            var structs = new Dictionary<string, List<string>>();
            foreach (Match match in Regex.Matches(code, @"typedef\s+struct\s+(c2g2_\w+)\s*\{(.*?)\}\s*\1\s*;", RegexOptions.Singleline))
            {
                var fields = new List<string>();
                foreach (string raw in match.Groups[2].Value.Split(';'))
                {
                    string member = Regex.Replace(raw, @"\s+", " ").Trim();
                    if (member.Length == 0) continue;
                    Match pointer = Regex.Match(member, @"\(\s*\*\s*(\w+)\s*\)");
                    fields.Add(pointer.Success ? pointer.Groups[1].Value : Regex.Match(member, @"(\w+)\s*(\[[^\]]*\])?$").Groups[1].Value);
                }
                structs[match.Groups[1].Value] = fields;
            }
            return structs;
        }
    }
}
