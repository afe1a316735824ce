"""Only what pyproject.toml cannot say: a wheel that carries libc2g2 beside
the package (copied into c2g2/ before the build, as build_wheel.py --library
does) is tagged for this platform instead of every one."""
import os

from setuptools import setup
from setuptools.dist import Distribution

HERE = os.path.dirname(os.path.abspath(__file__))
BUNDLED = any(os.path.isfile(os.path.join(HERE, "c2g2", name)) for name in ("libc2g2.so", "libc2g2.dylib", "c2g2.dll"))


class _Distribution(Distribution):
    def has_ext_modules(self):
        return BUNDLED


setup(distclass=_Distribution)
