#!/usr/bin/env python3
"""Runs a test script inside Blender, as ctest does:
    run_in_blender.py --zip ADDON.zip --script test_addon.py [--assets DIR] [--gui]
headless (-b), or with --gui in a window (under Xvfb when there is no display) with simulated events.
Blender's user folders go to a temporary directory, so the add-on is installed there and the user's own
Blender setup is never touched; the speech comes from espeak-ng. Exits 77 (skipped) without blender,
espeak-ng or (for --gui without a display) xvfb-run, else with Blender's status.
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
    parser.add_argument("--gui", action="store_true")
    args = parser.parse_args()
    needed = {"blender": os.environ.get("C2G2_BLENDER") or shutil.which("blender"),
              "espeak-ng": shutil.which("espeak-ng")}
    if args.gui and not os.environ.get("DISPLAY"):
        needed["xvfb-run"] = shutil.which("xvfb-run")
    missing = [name for name, path in needed.items() if not path]
    if missing:
        print("skipped: %s not found" % ", ".join(missing))
        return SKIPPED
    blender, espeak = needed["blender"], needed["espeak-ng"]
    with tempfile.TemporaryDirectory(prefix="c2g2_blender_") as work:
        speech = os.path.join(work, "line.wav")
        subprocess.run([espeak, "-w", speech, LINE], check=True)
        env = dict(os.environ, BLENDER_USER_SCRIPTS=os.path.join(work, "scripts"),
                   BLENDER_USER_CONFIG=os.path.join(work, "config"))
        mode = ["--enable-event-simulate"] if args.gui else ["-b", "--python-exit-code", "1"]
        command = [blender, "--factory-startup"] + mode + ["--python", args.script, "--",
                                                           "--zip", os.path.abspath(args.zip), "--work", work,
                                                           "--speech", speech]
        if args.assets and os.path.isdir(os.path.join(args.assets, "characters")):
            command += ["--assets", args.assets]
        if "xvfb-run" in needed:
            command = [needed["xvfb-run"], "-a", "-s", "-screen 0 1280x800x24"] + command
        try:
            return subprocess.run(command, env=env, timeout=600).returncode
        except subprocess.TimeoutExpired:
            print("Blender did not finish within 10 minutes")
            return 1


if __name__ == "__main__":
    sys.exit(main())
