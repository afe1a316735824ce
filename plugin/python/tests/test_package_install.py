"""The binding as an installed package, in fresh virtual environments.

    /usr/bin/python3 test_package_install.py WORK_DIR

Builds the wheel offline with this interpreter (plugin/python/build_wheel.py:
pip, setuptools and wheel, no index), installs it with pip into a new venv
(no system site packages, no network) and runs package_smoke.py there from
outside the source tree: once pure Python, finding the library through
C2G2_LIBRARY, once with the library carried beside the package and
C2G2_LIBRARY unset. Also checks that the source checkout's binding finds the
build tree's library. C2G2_LIBRARY names the built library and
C2G2_DEFAULT_MODEL the shipped models/default; C2G2_BUILD_DIR the build tree.
Exit 77 (skipped) when venv, pip or wheel is missing.
"""
import importlib.util
import os
import shutil
import subprocess
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
PACKAGE_ROOT = os.path.dirname(HERE)
sys.path.insert(0, PACKAGE_ROOT)
import build_wheel  # noqa: E402

LIBRARY = os.environ.get("C2G2_LIBRARY", "")
MISSING = [m for m in ("venv", "ensurepip", "pip", "setuptools", "wheel") if importlib.util.find_spec(m) is None]
if MISSING or not os.path.isfile(LIBRARY) or len(sys.argv) < 2:
    print("skipped: needs %s, C2G2_LIBRARY naming libc2g2 (%r) and WORK_DIR"
          % (", ".join(MISSING) or "nothing more", LIBRARY))
    sys.exit(77)
WORK = os.path.abspath(sys.argv.pop(1))


def run(command, env=None, cwd=None):
    result = subprocess.run(command, env=env, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if result.returncode != 0:
        raise AssertionError("%s exited with %d:\n%s" % (" ".join(command), result.returncode, result.stdout))
    return result.stdout


def clean_env(**extra):
    """The environment less anything that would point Python or the loader at the source tree."""
    env = {k: v for k, v in os.environ.items()
           if k not in ("C2G2_LIBRARY", "PYTHONPATH", "PYTHONHOME", "LD_LIBRARY_PATH", "PIP_FIND_LINKS")}
    env.update(extra)
    env["PIP_NO_INDEX"] = "1"
    return env


class InstalledPackage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(WORK)
        cls.venv = os.path.join(WORK, "venv")
        run([sys.executable, "-m", "venv", cls.venv])
        cls.python = os.path.join(cls.venv, "bin", "python")

    def install_and_smoke(self, wheel, expect_library, **env):
        run([self.python, "-m", "pip", "install", "--no-index", "--no-deps", "--force-reinstall", "--quiet", wheel],
            env=clean_env())
        out = run([self.python, os.path.join(HERE, "package_smoke.py"), WORK], cwd=WORK,
                  env=clean_env(EXPECT_LIBRARY=expect_library, **env))
        self.assertIn("package smoke:", out)

    def test_1_pure_wheel_finds_the_library_through_c2g2_library(self):
        wheel = build_wheel.build_wheel(os.path.join(WORK, "pure"))
        self.assertTrue(wheel.endswith("-py3-none-any.whl"), wheel)
        self.install_and_smoke(wheel, LIBRARY, C2G2_LIBRARY=LIBRARY)

    def test_2_wheel_with_the_library_beside_the_package(self):
        wheel = build_wheel.build_wheel(os.path.join(WORK, "bundled"), library=LIBRARY)
        self.assertFalse(wheel.endswith("-none-any.whl"), "a wheel with a native library is platform-specific: " + wheel)
        self.install_and_smoke(wheel, "beside")

    def test_3_the_checkout_finds_the_build_tree(self):
        build_dir = os.environ.get("C2G2_BUILD_DIR")
        if not build_dir:
            self.skipTest("C2G2_BUILD_DIR not set")
        code = "import c2g2._native as n; print(n.library_path())"
        found = run([sys.executable, "-c", code], cwd=WORK,
                    env=clean_env(PYTHONPATH=PACKAGE_ROOT, C2G2_BUILD_DIR=build_dir)).strip()
        self.assertEqual(os.path.realpath(found), os.path.realpath(LIBRARY))


if __name__ == "__main__":
    unittest.main()
