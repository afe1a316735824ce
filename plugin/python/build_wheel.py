"""Builds the c2g2 wheel offline with this interpreter's pip, setuptools and
wheel (Debian: python3-pip python3-setuptools python3-wheel), from a copy of
the package so the source tree stays clean.

    python3 plugin/python/build_wheel.py OUT_DIR [--library /path/to/libc2g2.so]

--library copies the library into the wheel beside the package (a wheel for
this platform); without it the wheel is pure Python and finds the library as
c2g2/_native.py describes. Prints the wheel's path.
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def build_wheel(out_dir, library=None):
    """The path of the wheel built into out_dir."""
    os.makedirs(out_dir, exist_ok=True)
    with tempfile.TemporaryDirectory() as stage:
        for name in ("pyproject.toml", "setup.py"):
            shutil.copy(os.path.join(HERE, name), stage)
        shutil.copytree(os.path.join(HERE, "c2g2"), os.path.join(stage, "c2g2"),
                        ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "libc2g2*", "c2g2.dll"))
        if library:
            shutil.copy(os.path.realpath(library), os.path.join(stage, "c2g2", bundled_name(library)))
        for old in glob.glob(os.path.join(out_dir, "c2g2-*.whl")):
            os.remove(old)
        subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-build-isolation", "--no-index", "--no-deps",
                        "--quiet", "--wheel-dir", out_dir, stage], check=True)
    built = glob.glob(os.path.join(out_dir, "c2g2-*.whl"))
    if len(built) != 1:
        raise RuntimeError("expected one c2g2 wheel in %s, found %s" % (out_dir, built))
    return built[0]


def bundled_name(library):
    """The name the binding looks for beside the package (_native.LIBRARY_NAMES)."""
    if library.endswith(".dll"):
        return "c2g2.dll"
    return "libc2g2.dylib" if library.endswith(".dylib") else "libc2g2.so"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out_dir")
    parser.add_argument("--library", help="libc2g2 to carry beside the package")
    args = parser.parse_args()
    print(build_wheel(args.out_dir, args.library))


if __name__ == "__main__":
    main()
