"""The ctypes binding declares exactly the C ABI of the headers.

Parses every C2G2_API declaration of c2g2.h and c2g2_plugin.h and compares
them with _native._PROTOTYPES: the same functions, the same argument counts,
void where the header returns void; and the binding's ctypes structs have the
header structs' fields in order. Needs neither the library nor a model.
C2G2_HEADER / C2G2_PLUGIN_HEADER override the header paths.
"""
import os
import re
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, os.path.join(HERE, ".."))

from c2g2 import _native  # noqa: E402  (declares prototypes; loads nothing)

HEADERS = [
    os.environ.get("C2G2_HEADER") or os.path.join(ROOT, "sdk", "include", "c2g2", "c2g2.h"),
    os.environ.get("C2G2_PLUGIN_HEADER") or os.path.join(ROOT, "plugin", "include", "c2g2", "c2g2_plugin.h"),
]

# The binding's struct for each header struct.
STRUCTS = {
    "c2g2_model_reader": _native.ModelReader,
    "c2g2_run_options": _native.RunOptions,
    "c2g2_option_limits": _native.OptionLimits,
    "c2g2_retarget_options": _native.RetargetOptions,
    "c2g2_export_options": _native.ExportOptions,
    "c2g2_marker": _native.Marker,
    "c2g2_body_capsule": _native.BodyCapsule,
    "c2g2_character_load_options": _native.CharacterLoadOptions,
    "c2g2_stream_options": _native.StreamOptions,
}


def code_of(text):
    """The header without comments and preprocessor lines (so no #define of C2G2_API is read)."""
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    return "\n".join(line for line in text.split("\n") if not line.lstrip().startswith("#"))


def split_top_level(params):
    """Splits a parameter list at the commas outside parentheses."""
    parts, depth, current = [], 0, ""
    for ch in params:
        if ch == "," and depth == 0:
            parts.append(current)
            current = ""
            continue
        depth += {"(": 1, ")": -1}.get(ch, 0)
        current += ch
    parts.append(current)
    return [p.strip() for p in parts if p.strip()]


def exported_functions(code):
    """{name without c2g2_: (returns_void, argument count)} of the C2G2_API declarations.
    static inline helpers carry no C2G2_API and are not exported, so they are not read."""
    functions = {}
    for match in re.finditer(r"\bC2G2_API\b([^;{]*);", code):
        declaration = match.group(1)
        head = re.match(r"\s*(.*?)\bc2g2_(\w+)\s*\((.*)\)\s*$", declaration, flags=re.S)
        if not head:
            raise ValueError("cannot read the declaration %r" % declaration.strip())
        returns, name, params = head.groups()
        args = split_top_level(params)
        if args == ["void"]:
            args = []
        functions[name] = (returns.split() == ["void"], len(args))
    return functions


def struct_fields(code):
    """{struct name: [field names]} of the typedef'd structs with a body."""
    structs = {}
    for match in re.finditer(r"typedef\s+struct\s+(c2g2_\w+)\s*\{(.*?)\}\s*\1\s*;", code, flags=re.S):
        fields = []
        for member in match.group(2).split(";"):
            member = " ".join(member.split())
            if not member:
                continue
            pointer = re.search(r"\(\s*\*\s*(\w+)\s*\)", member)  # a function pointer: int64_t (*size)(...)
            fields.append(pointer.group(1) if pointer else re.search(r"(\w+)\s*(\[[^\]]*\])?$", member).group(1))
        structs[match.group(1)] = fields
    return structs


def binding_functions(prototypes):
    return {name: (restype is None, len(argtypes)) for name, (restype, argtypes) in prototypes.items()}


def differences(header, binding):
    """What differs between the header's and the binding's function tables, one line each."""
    out = ["c2g2_%s: declared in the headers, missing from _native._PROTOTYPES" % n
           for n in sorted(set(header) - set(binding))]
    out += ["c2g2_%s: in _native._PROTOTYPES, not declared in the headers" % n
            for n in sorted(set(binding) - set(header))]
    for name in sorted(set(header) & set(binding)):
        (h_void, h_args), (b_void, b_args) = header[name], binding[name]
        if h_args != b_args:
            out.append("c2g2_%s: %d arguments in the header, %d in the binding" % (name, h_args, b_args))
        if h_void != b_void:
            out.append("c2g2_%s: the header returns %s, the binding %s" % (
                name, "void" if h_void else "a value", "None" if b_void else "a value"))
    return out


def read_code():
    code = ""
    for path in HEADERS:
        with open(path, encoding="utf-8") as f:
            code += code_of(f.read()) + "\n"
    return code


class BindingMatchesHeaders(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.code = read_code()
        cls.header = exported_functions(cls.code)

    def test_the_parser_reads_the_headers(self):
        # Spot checks, so a parser that reads nothing (or too much) cannot pass.
        self.assertEqual(self.header["version_string"], (False, 0))
        self.assertEqual(self.header["model_destroy"], (True, 1))
        self.assertEqual(self.header["session_inbetween_with_options"], (False, 7))
        self.assertEqual(self.header["set_log_callback"], (True, 2))
        self.assertEqual(self.header["clip_sample_pose"], (False, 7))
        self.assertGreater(len(self.header), 100)
        # The static inline ABI helpers are in the headers but are no exports.
        self.assertIn("c2g2_check_abi_structs_", self.code)
        self.assertIn("c2g2_plugin_check_abi_structs_", self.code)
        self.assertNotIn("check_abi_structs_", self.header)
        self.assertNotIn("plugin_check_abi_structs_", self.header)

    def test_the_comparison_names_what_differs(self):
        damaged = dict(self.header)  # a binding that would match, then four faults
        del damaged["session_cancel"]
        damaged["session_set_seed"] = (False, 3)
        damaged["model_destroy"] = (False, 1)
        damaged["session_frobnicate"] = (False, 1)
        found = differences(self.header, damaged)
        self.assertEqual(len(found), 4, found)
        self.assertIn("c2g2_session_cancel: declared in the headers, missing from _native._PROTOTYPES", found)
        self.assertIn("c2g2_session_set_seed: 2 arguments in the header, 3 in the binding", found)
        self.assertIn("c2g2_model_destroy: the header returns void, the binding a value", found)
        self.assertIn("c2g2_session_frobnicate: in _native._PROTOTYPES, not declared in the headers", found)

    def test_every_exported_function_is_bound_with_its_argument_count(self):
        found = differences(self.header, binding_functions(_native._PROTOTYPES))
        self.assertEqual(found, [], "\n" + "\n".join(found))

    def test_the_binding_structs_have_the_header_fields_in_order(self):
        structs = struct_fields(self.code)
        self.assertEqual(structs["c2g2_model_reader"], ["struct_size", "reserved", "user_data", "size", "read"])
        self.assertEqual(sorted(structs), sorted(STRUCTS),
                         "a public struct the binding does not mirror (or the reverse)")
        for name, binding in STRUCTS.items():
            self.assertEqual([field for field, _ in binding._fields_], structs[name], name)


if __name__ == "__main__":
    unittest.main()
