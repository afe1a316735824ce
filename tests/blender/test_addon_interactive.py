"""The add-on's operators as the interface runs them: Blender with a window (under Xvfb) and
--enable-event-simulate, started by run_in_blender.py --gui. A run from the interface computes on its own
thread while Blender's timers keep firing (the interface stays live), and Esc, a real key event, cancels it
through the operator's modal handler, leaving the scene as it was. A run left alone writes its Action.

Blender's event loop drives the steps below (bpy.app.timers); the script ends Blender with os._exit and
its status: 0 when every check held.
"""
import os
import sys
import traceback

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_support import ARGS, c2g2, import_character, sdk, write_mannequin  # noqa: E402

TICK = 0.1
state = {"phase": "start", "ticks": 0, "job": None, "seen": [], "failures": []}


def check(condition, message):
    if not condition:
        state["failures"].append(message)
        print("FAIL:", message, flush=True)


def view3d():
    window = bpy.context.window_manager.windows[0]
    area = next(a for a in window.screen.areas if a.type == "VIEW_3D")
    region = next(r for r in area.regions if r.type == "WINDOW")
    return window, area, region


def invoke_generate(**options):
    window, area, region = view3d()
    with bpy.context.temp_override(window=window, area=area, region=region):
        return bpy.ops.c2g2.generate("INVOKE_DEFAULT", audio_path=ARGS.speech, **options)


def finish():
    for message in state["failures"]:
        print("FAIL:", message, flush=True)
    print("interactive checks:", "failed" if state["failures"] else "passed", flush=True)
    os._exit(1 if state["failures"] else 0)


def step():
    state["ticks"] += 1
    if state["ticks"] > 600:  # a minute: something hangs
        check(False, "phase %s did not end within a minute" % state["phase"])
        finish()
    phase = state["phase"]
    jobs = c2g2.operators.running_jobs()
    if phase == "start":
        obj = import_character(write_mannequin())
        state["obj"] = obj
        # DDPM's full 500 steps a window: seconds, long enough to press Esc in the middle.
        check(invoke_generate(sampler="ddpm", steps=500, seed=1) == {"RUNNING_MODAL"}, "the run did not go modal")
        state["phase"] = "running"
    elif phase == "running":
        if not jobs:
            check(False, "the run ended before Esc was pressed")
            finish()
        job = next(iter(jobs))
        state["job"] = job
        state["seen"].append(job.progress[0])
        # Esc once the timers have seen the run advance: the interface is live while it computes.
        if len(set(state["seen"]) - {0}) >= 3:
            window = bpy.context.window_manager.windows[0]
            window.event_simulate(type="ESC", value="PRESS")
            window.event_simulate(type="ESC", value="RELEASE")
            state["phase"] = "cancelling"
    elif phase == "cancelling":
        if jobs:
            return TICK
        job, obj = state["job"], state["obj"]
        check(isinstance(job.error, sdk.CancelledError), "the run ended with %r, not a cancel" % (job.error,))
        check(job.progress[0] < job.progress[1], "the run went to its end: %r" % (job.progress,))
        check(obj.animation_data is None or obj.animation_data.action is None, "a cancelled run wrote an Action")
        check(invoke_generate(steps=10, seed=2) == {"RUNNING_MODAL"}, "the second run did not go modal")
        state["phase"] = "second"
    elif phase == "second":
        if jobs:
            return TICK
        obj = state["obj"]
        action = obj.animation_data.action if obj.animation_data else None
        check(action is not None and "c2g2_motion" in action, "the run left alone wrote no Action")
        finish()
    return TICK


def guarded_step():
    try:
        return step()
    except Exception:
        traceback.print_exc()
        state["failures"].append("an exception in phase " + state["phase"])
        finish()


bpy.app.timers.register(guarded_step, first_interval=1.0)
