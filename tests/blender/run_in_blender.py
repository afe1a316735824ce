#!/usr/bin/env python3
"""Runs a test script inside headless Blender, as ctest does:
    run_in_blender.py --zip ADDON.zip --script test_addon.py [--assets DIR]
Blender's user folders go to a temporary directory, so the add-on is installed there and the user's own
Blender setup is never touched; the speech comes from espeak-ng. Exits 77 (skipped) without blender or
espeak-ng, else with Blender's status.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

SKIPPED = 77
LINE = "The gestures follow the speech, so a character can point, shrug and count on its fingers while it talks."


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--zip", required=True)
    parser.add_argument("--script", required=True)
    parser.add_argument("--assets")
    args = parser.parse_args()
    blender = os.environ.get("C2G2_BLENDER") or shutil.which("blender")
    espeak = shutil.which("espeak-ng")
    if not blender or not espeak:
        print("skipped: %s not found" % ("blender" if not blender else "espeak-ng"))
        return SKIPPED
    with tempfile.TemporaryDirectory(prefix="c2g2_blender_") as work:
        speech = os.path.join(work, "line.wav")
        subprocess.run([espeak, "-w", speech, LINE], check=True)
        env = dict(os.environ, BLENDER_USER_SCRIPTS=os.path.join(work, "scripts"),
                   BLENDER_USER_CONFIG=os.path.join(work, "config"))
        command = [blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python", args.script, "--",
                   "--zip", os.path.abspath(args.zip), "--work", work, "--speech", speech]
        if args.assets and os.path.isdir(os.path.join(args.assets, "characters")):
            command += ["--assets", args.assets]
        return subprocess.run(command, env=env).returncode


if __name__ == "__main__":
    sys.exit(main())
