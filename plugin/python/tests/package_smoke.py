"""Run by test_package_install.py with a virtual environment's interpreter,
outside the source tree: the installed c2g2 package loads libc2g2 (where
EXPECT_LIBRARY says, "beside" for the copy inside the package), generates a
take on the built-in model (C2G2_DEFAULT_MODEL), retargets it onto the
mannequin, samples a pose and exports a glb into OUT_DIR. Exit 0 on success."""
import math
import os
import sys
import typing

import c2g2
from c2g2 import _native

package_dir = os.path.dirname(os.path.abspath(c2g2.__file__))
assert os.path.realpath(package_dir).startswith(os.path.realpath(sys.prefix)), (package_dir, sys.prefix)
assert os.path.isfile(os.path.join(package_dir, "py.typed")), "py.typed is installed"
expected = os.environ["EXPECT_LIBRARY"]
found = _native.library_path()
if expected == "beside":
    assert found == os.path.join(package_dir, "libc2g2.so"), found
else:
    assert found == expected, (found, expected)
assert c2g2.version() == "0.1.0"

# The public classes' type hints resolve.
for function in (c2g2.Session.generate, c2g2.Model.load, c2g2.retarget, c2g2.Clip.sample_pose, c2g2.Stream.read_time):
    hints = typing.get_type_hints(function)
    assert "return" in hints, function

model = c2g2.Model.load(os.environ["C2G2_DEFAULT_MODEL"])
session = c2g2.Session(model).configure(sampler="ddim", steps=3, seed=4, threads=1)
session.set_speech_samples([0.3 * math.sin(2 * math.pi * 150 * i / 16000) * (0.5 + 0.5 * math.sin(8 * math.pi * i / 16000))
                            for i in range(32000)])
take, _ = session.generate()
assert take.frames == session.take_frame_count > 0
clip = c2g2.retarget(c2g2.Character.mannequin(), take, mask="upper")
rotations, _ = clip.sample_pose(0.5)
assert all(abs(sum(v * v for v in q) - 1.0) < 1e-4 for q in rotations)
out = os.path.join(sys.argv[1], "smoke.glb")
clip.export(out)
with open(out, "rb") as f:
    assert f.read(4) == b"glTF"
print("package smoke: %s from %s, %d frames" % (package_dir, found, take.frames))
