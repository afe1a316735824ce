#!/usr/bin/env python3
"""Builds the Blender add-on's zip (Preferences > Add-ons > Install): the add-on (plugin/blender/c2g2) with
the SDK's Python binding inside it as c2g2.binding.

    make_addon_zip.py --out c2g2_blender.zip [--library BUILD/lib/libc2g2.so] [--model models/default]

--library and --model are written into the zip as the build tree's paths, the add-on's last place to look
(after its preferences and $C2G2_LIBRARY / $C2G2_MODEL); leave them out for a zip to give to others.
"""
import argparse
import json
import os
import sys
import tempfile
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
ADDON = os.path.join(HERE, "c2g2")
BINDING = os.path.normpath(os.path.join(HERE, "..", "python", "c2g2"))


def sources(folder):
    return sorted(n for n in os.listdir(folder) if n.endswith(".py") or n == "py.typed")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--library")
    parser.add_argument("--model")
    args = parser.parse_args()
    build_tree = {key: os.path.abspath(value) for key, value in (("library", args.library), ("model", args.model))
                  if value}
    out = os.path.abspath(args.out)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    fd, staged = tempfile.mkstemp(prefix=".c2g2_blender.", suffix=".zip", dir=os.path.dirname(out))
    os.close(fd)
    try:
        with zipfile.ZipFile(staged, "w", zipfile.ZIP_DEFLATED) as z:
            for name in sources(ADDON):
                z.write(os.path.join(ADDON, name), "c2g2/" + name)
            for name in sources(BINDING):
                z.write(os.path.join(BINDING, name), "c2g2/binding/" + name)
            if build_tree:
                z.writestr("c2g2/build_tree.json", json.dumps(build_tree, indent=1) + "\n")
        os.chmod(staged, 0o644)
        os.replace(staged, out)
    except BaseException:
        os.unlink(staged)
        raise
    return 0


if __name__ == "__main__":
    sys.exit(main())
