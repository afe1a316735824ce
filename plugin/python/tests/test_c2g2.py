"""Tests of the ctypes binding against libc2g2.so.

C2G2_LIBRARY names the library (exit 77, skipped, when it is missing);
C2G2_TEST_PACK a model pack directory for the generation tests (skipped
without one); C2G2_DEFAULT_MODEL the shipped models/default for the run
options and option limits. Run with /usr/bin/python3.
"""
import ctypes
import json
import math
import os
import sys
import tempfile
import threading
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

LIBRARY = os.environ.get("C2G2_LIBRARY", "")
if not LIBRARY or not os.path.isfile(LIBRARY):
    print("skipped: C2G2_LIBRARY does not name libc2g2.so (%r)" % LIBRARY)
    sys.exit(77)

import c2g2  # noqa: E402


def speech(seconds=5.0):
    """A gliding tone with syllable-rate loudness changes, at 16 kHz."""
    out = []
    for i in range(int(seconds * 16000)):
        t = i / 16000.0
        envelope = 0.5 + 0.5 * math.sin(2 * math.pi * 4.0 * t)
        out.append(0.3 * envelope * math.sin(2 * math.pi * (140.0 + 40.0 * math.sin(t)) * t))
    return out


def swaying_motion(frames=20):
    """Every bone pointing down, swaying sideways: a valid unit TED Expressive motion."""
    dirs = []
    for f in range(frames):
        a = 0.3 * math.sin(0.4 * f)
        for _ in range(42):
            dirs += [math.sin(a), math.cos(a), 0.0]
    return c2g2.Motion.create("ted_expressive", dirs, frames)


class WithoutModel(unittest.TestCase):
    def test_version_and_abi(self):
        self.assertEqual(c2g2.version(), "0.1.0")

    def test_errors_raise_with_the_library_message(self):
        with self.assertRaises(c2g2.C2g2Error) as caught:
            c2g2.Model.load("/nonexistent/pack.c2g2")
        self.assertEqual(caught.exception.status, 2)
        self.assertIn("/nonexistent/pack.c2g2", str(caught.exception))
        with self.assertRaises(c2g2.C2g2Error) as caught:
            c2g2.Motion.create("ted_expressive", [0.0] * 5, 1)
        self.assertEqual(caught.exception.status, 1)
        self.assertIn("count", str(caught.exception))

    def test_motion_round_trips_through_both_formats(self):
        m = swaying_motion()
        self.assertEqual((m.frames, m.bone_count, m.skeleton, m.representation), (20, 42, "ted_expressive", c2g2.UNIT))
        for fmt in (c2g2.JSON, c2g2.C2M):
            back = c2g2.Motion.decode(m.encode(fmt), fmt)
            self.assertEqual(back.dirs(), m.dirs())
        with tempfile.TemporaryDirectory() as d:
            m.write(os.path.join(d, "take.c2m"))
            self.assertEqual(c2g2.Motion.read(os.path.join(d, "take.c2m")).dirs(), m.dirs())

    def test_structs_keep_their_own_size_when_the_library_writes_more(self):
        # A binding older than the library declares fewer fields than *_init writes.
        class OlderRunOptions(ctypes.Structure):
            _fields_ = c2g2._native.RunOptions._fields_[:4]

        o = c2g2._native.new_struct(OlderRunOptions, "run_options_init")
        self.assertEqual(o.struct_size, ctypes.sizeof(OlderRunOptions))
        self.assertEqual((o.sampler, o.threads), (-1, -1))

    def test_closed_handles_are_refused_in_python(self):
        m = swaying_motion()
        m.close()
        m.close()  # twice is fine
        # ctypes wraps the binding's ValueError in an ArgumentError.
        with self.assertRaises((ValueError, ctypes.ArgumentError)) as caught:
            m.frames
        self.assertIn("Motion is closed", str(caught.exception))

    def test_retarget_sample_and_export(self):
        character = c2g2.Character.mannequin()
        self.assertIn("hips", character.joint_names())
        self.assertEqual(character.joint_parent(character.find_joint("hips")), -1)
        self.assertIn("mixamo", c2g2.retarget_presets())
        clip = c2g2.retarget(character, swaying_motion(), mask="upper")
        self.assertEqual(clip.frames, 20)
        self.assertAlmostEqual(clip.duration, 19 / 15.0)
        rotations, translations = clip.sample_pose(0.5)
        self.assertEqual(len(rotations), character.joint_count)
        self.assertEqual(len(translations), character.joint_count)
        for q in rotations:
            self.assertAlmostEqual(sum(v * v for v in q), 1.0, places=5)
        looped, _ = clip.sample_pose(clip.duration + 0.5, c2g2.LOOP)
        for a, b in zip(rotations, looped):
            self.assertAlmostEqual(abs(sum(x * y for x, y in zip(a, b))), 1.0, places=5)
        glb = clip.encode_glb("wave")
        marked = clip.encode_glb("wave", markers=[("stroke", 0.5), ("speech_onset", 0.1, "hello")])
        self.assertNotIn(b"c2g2_markers", glb)
        self.assertIn(b"c2g2_markers", marked)
        self.assertLess(marked.index(b"speech_onset"), marked.index(b'"stroke"'))
        with self.assertRaises(c2g2.C2g2Error):
            clip.encode_glb("wave", markers=[("", 0.5)])
        self.assertEqual(glb[:4], b"glTF")
        self.assertEqual(c2g2.Character.from_glb(glb, "exported").clip_names(), ["wave"])
        with tempfile.TemporaryDirectory() as d:
            clip.export(os.path.join(d, "hero.bvh"))
            with open(os.path.join(d, "hero.bvh")) as f:
                self.assertTrue(f.read().startswith("HIERARCHY"))
            clip.export_preview(os.path.join(d, "preview.png"), [0, 10])
            with open(os.path.join(d, "preview.png"), "rb") as f:
                self.assertEqual(f.read(4), b"\x89PNG")
            with self.assertRaises(c2g2.C2g2Error) as caught:
                clip.export(os.path.join(d, "hero.fbx"))
            self.assertIn("hero.fbx", str(caught.exception))
        with self.assertRaises(c2g2.C2g2Error) as caught:
            c2g2.retarget(character, swaying_motion(), mask="tentacles")
        self.assertIn("tentacles", str(caught.exception))

    def test_proportions_option_reaches_the_retargeter(self):
        character = c2g2.Character.mannequin()
        # The mannequin's arms match the generated skeleton's: auto copies directions, on fits the hands.
        self.assertIn("proportions (auto)", c2g2.retarget(character, swaying_motion()).report)
        self.assertIn("directions copied", c2g2.retarget(character, swaying_motion()).report)
        self.assertIn("hands placed", c2g2.retarget(character, swaying_motion(), proportions="on").report)
        self.assertNotIn("proportions", c2g2.retarget(character, swaying_motion(), proportions="off").report)
        with self.assertRaises(ValueError) as caught:
            c2g2.retarget(character, swaying_motion(), proportions="sometimes")
        self.assertIn("sometimes", str(caught.exception))

    def test_character_glb_round_trip(self):
        mannequin = c2g2.Character.mannequin()
        glb = mannequin.encode_glb()
        self.assertEqual(glb[:4], b"glTF")
        self.assertEqual(c2g2.Character.from_glb(glb).joint_names(), mannequin.joint_names())

    def test_outside_uris_need_allow_outside_uris(self):
        glb = c2g2.Character.mannequin().encode_glb()
        json_size = int.from_bytes(glb[12:16], "little")
        gltf = json.loads(glb[20:20 + json_size])
        bin_size = int.from_bytes(glb[20 + json_size:24 + json_size], "little")
        gltf["buffers"][0]["uri"] = "../hero.bin"
        with tempfile.TemporaryDirectory() as d:
            os.mkdir(os.path.join(d, "hero"))
            with open(os.path.join(d, "hero.bin"), "wb") as f:
                f.write(glb[28 + json_size:28 + json_size + bin_size])
            path = os.path.join(d, "hero", "hero.gltf")
            with open(path, "w") as f:
                json.dump(gltf, f)
            with self.assertRaises(c2g2.C2g2Error) as caught:
                c2g2.Character.load(path)
            self.assertEqual(caught.exception.status, 1)
            self.assertIn('uri "../hero.bin" points outside', str(caught.exception))
            self.assertEqual(c2g2.Character.load(path, allow_outside_uris=True).joint_count,
                             c2g2.Character.mannequin().joint_count)

    def test_maps_from_presets_json_and_detection(self):
        self.assertEqual(c2g2.RetargetMap.preset("mixamo").name, "mixamo")
        detected = c2g2.RetargetMap.detect(c2g2.Character.mannequin())
        self.assertTrue(detected.name)
        self.assertGreater(detected.detection_confidence, 0.9)
        report = detected.detection_report()
        self.assertEqual(report["format"], "c2g2-retarget-detection")
        self.assertEqual(report["method"], "names and structure")
        self.assertEqual(len(report["bones"]), 52)
        self.assertEqual(report["bones"][0], {"bone": "hips", "joint": "hips", "joint_index": 0, "by": "both",
                                              "why": report["bones"][0]["why"]})
        with self.assertRaises(c2g2.C2g2Error) as caught:
            c2g2.RetargetMap.preset("mixamo").detection_confidence
        self.assertIn("was not detected", str(caught.exception))
        with self.assertRaises(c2g2.C2g2Error) as caught:
            c2g2.RetargetMap.from_json("{", "broken.json")
        self.assertIn("broken.json", str(caught.exception))


def pack_tests(variable, seconds):
    """A TestCase base on the pack the environment `variable` names (skipped
    without one), with `seconds` of speech."""
    pack = os.environ.get(variable, "")

    @unittest.skipUnless(pack and os.path.isdir(pack), "%s does not name a model pack" % variable)
    class OnPack(unittest.TestCase):
        @classmethod
        def setUpClass(cls):
            cls.pack = pack
            cls.model = c2g2.Model.load(pack)
            cls.speech = speech(seconds)

    return OnPack


class WithModel(pack_tests("C2G2_TEST_PACK", 5.0)):
    def session(self, seed):
        s = c2g2.Session(self.model).configure(sampler="ddim", steps=4, seed=seed, threads=1)
        s.set_speech_samples(self.speech)
        return s

    def test_model_description(self):
        self.assertEqual(self.model.skeleton, "ted_expressive")
        self.assertEqual(self.model.pose_dim, 126)
        self.assertTrue(self.model.has_speaker_decoder)
        self.assertGreater(self.model.parameter_count, 1000000)
        with open(os.path.join(self.pack, "manifest.json")) as f:
            manifest = json.load(f)
        self.assertEqual(self.model.manifest["name"], manifest["name"])
        self.assertAlmostEqual(self.model.guidance_scale, manifest["diffusion"]["guidance_scale"])

    def test_generate_is_reproducible_and_inbetween_keeps_the_rest(self):
        s = self.session(5)
        take, real = s.generate()
        self.assertIsNone(real)
        self.assertEqual(take.frames, s.take_frame_count)
        self.assertEqual(take.provenance("seed"), "5")
        self.assertEqual(self.session(5).generate()[0].dirs(), take.dirs())
        stronger, _ = self.session(5).configure(guidance=3.0).generate()
        self.assertEqual(float(stronger.provenance("guidance_scale")), 3.0)
        self.assertNotEqual(stronger.dirs(), take.dirs())
        self.assertEqual(self.session(5).configure(guidance=3.0).configure(guidance=-1).generate()[0].dirs(), take.dirs())
        s.configure(seed=6)
        edited, _ = s.inbetween(take, 40, 60)
        a, b = take.dirs(), edited.dirs()
        self.assertEqual(a[:36 * 126], b[:36 * 126])
        self.assertNotEqual(a[40 * 126:60 * 126], b[40 * 126:60 * 126])

    def test_pins_speech_onsets_and_a_characters_speaker_reference(self):
        s = self.session(7)
        take, _ = s.generate()
        s.set_pin_from_motion(50, take, 10)
        s.set_pin(20, take.dirs()[30 * 126:31 * 126])
        self.assertEqual(s.pin_frames(), [20, 50])
        pinned, _ = s.generate()
        a, b = take.dirs(), pinned.dirs()
        for frame, source in ((50, 10), (20, 30)):
            worst = max(abs(x - y) for x, y in zip(b[frame * 126:(frame + 1) * 126], a[source * 126:(source + 1) * 126]))
            self.assertLess(worst, 1e-5)
        s.remove_pin(20)
        self.assertEqual(s.pin_frames(), [50])
        s.clear_pins()
        with self.assertRaises(c2g2.C2g2Error):
            s.set_pin_radius(0)

        self.assertEqual(len(s.speech()), len(self.speech))
        onsets = c2g2.detect_onsets(self.speech)
        self.assertTrue(all(0 <= t <= len(self.speech) / 16000 for t in onsets))
        self.assertEqual(len(take.joint_parents()), 43)
        strokes = take.strokes()
        self.assertTrue(strokes)
        self.assertEqual(strokes, sorted(strokes))
        self.assertTrue(all(abs(t * 15 - round(t * 15)) < 1e-9 and t < take.frames / 15 for t in strokes))

        capsules = c2g2.Character.mannequin().body_capsules()
        self.assertEqual([c["part"] for c in capsules][:5], ["torso"] * 4 + ["head"])
        self.assertEqual({c["side"] for c in capsules if c["part"] == "hand"}, {"left", "right"})
        reference = c2g2.Character.mannequin(with_mesh=False).speaker_reference(self.model)
        self.assertEqual(len(reference), 126)
        s.set_reference(reference)
        self.assertIsNotNone(s.generate()[1])

    def test_progress_and_cancel(self):
        s = self.session(1)
        seen = []
        s.set_progress(lambda done, total: seen.append((done, total)) or done >= 2)
        with self.assertRaises(c2g2.CancelledError):
            s.generate()
        self.assertEqual(seen[-1][0], 2)
        s.set_progress(None)

        # cancel() from another thread while the run waits in its callback.
        started, cancelled = threading.Event(), threading.Event()

        def progress(done, total):
            if done == 1:
                started.set()
                cancelled.wait(10)
            return False

        s.set_progress(progress)
        canceller = threading.Thread(target=lambda: (started.wait(10), s.cancel(), cancelled.set()))
        canceller.start()
        with self.assertRaises(c2g2.CancelledError):
            s.generate()
        canceller.join()
        s.set_progress(None)
        self.assertIsNotNone(s.generate()[0])


class RunOptionsAndLimits(pack_tests("C2G2_DEFAULT_MODEL", 2.0)):
    def session(self):
        s = c2g2.Session(self.model).configure(sampler="ddim", steps=3, seed=1, threads=1)
        s.set_speech_samples(self.speech)
        return s

    def test_option_limits_come_from_the_pack(self):
        limits = self.model.option_limits()
        defaults = self.model.manifest["sampler_defaults"]
        self.assertEqual(limits.default_sampler, defaults["sampler"])
        self.assertEqual(limits.default_seed, defaults["seed"])
        self.assertEqual(limits.max_ddim_steps, 500)  # the pack's schedule length
        self.assertAlmostEqual(limits.default_guidance_scale, self.model.guidance_scale)
        self.assertEqual((limits.min_pin_radius, limits.default_pin_radius, limits.max_pin_radius), (1, 8, 60))
        self.assertNotIn("struct_size", vars(limits))

    def test_run_options_apply_to_one_run(self):
        s = self.session()
        fast = c2g2.RunOptions(sampler="ddim", steps=2, seed=4, threads=1)
        take, _ = s.generate(options=fast)
        self.assertEqual((take.provenance("seed"), take.provenance("steps")), ("4", "2"))
        sticky, _ = s.generate()
        self.assertEqual((sticky.provenance("seed"), sticky.provenance("steps")), ("1", "3"))
        self.assertEqual(s.generate(options=fast)[0].dirs(), take.dirs())
        pack_seed = c2g2.RunOptions(sampler="ddim", steps=2, threads=1)
        self.assertEqual(s.generate(options=pack_seed)[0].provenance("seed"),
                         str(self.model.option_limits().default_seed))
        edited, _ = s.inbetween(take, 10, 20, options=c2g2.RunOptions(sampler="ddim", steps=2, seed=9, threads=1))
        self.assertEqual(edited.provenance("seed"), "9")
        self.assertEqual(edited.dirs()[:4 * 126], take.dirs()[:4 * 126])

    def test_out_of_range_options_are_refused_with_the_limit(self):
        s = self.session()
        too_many = self.model.option_limits().max_ddim_steps + 1
        with self.assertRaises(c2g2.C2g2Error) as caught:
            s.generate(options=c2g2.RunOptions(sampler="ddim", steps=too_many))
        self.assertEqual(caught.exception.status, 1)
        self.assertIn("DDIM takes 1 to 500 steps", str(caught.exception))
        with self.assertRaises(ValueError):
            c2g2.RunOptions(sampler="euler")
        with self.assertRaises(TypeError):
            s.generate(options={"steps": 2})

    def test_an_isa_cap_picks_the_kernels_and_is_recorded(self):
        self.assertEqual(c2g2.kernel_isa("portable"), "portable")
        self.assertIn(c2g2.kernel_isa(), ("avx512", "avx2", "portable"))
        s = self.session()
        capped = c2g2.kernel_isa("avx2")
        take, _ = s.generate(options=c2g2.RunOptions(sampler="ddim", steps=2, threads=1, isa="avx2"))
        self.assertEqual(take.provenance("kernels"), "libtorch" if capped == "portable" else capped)
        s.configure(sampler="ddim", steps=2, threads=1, isa="portable")
        self.assertEqual(s.generate()[0].provenance("kernels"), "libtorch")
        with self.assertRaises(ValueError):
            c2g2.RunOptions(isa="sse2")

    def test_a_device_is_recorded_and_cuda_without_it_is_a_clear_error(self):
        s = self.session()
        take, _ = s.generate(options=c2g2.RunOptions(sampler="ddim", steps=2, threads=1))
        self.assertEqual(take.provenance("device"), "cpu")
        try:
            take, _ = s.generate(options=c2g2.RunOptions(sampler="ddim", steps=2, threads=1, device="cuda"))
            self.assertEqual(take.provenance("device"), "cuda")
        except c2g2.C2g2Error as e:
            self.assertIn("CUDA is not available", str(e))
        with self.assertRaises(ValueError):
            c2g2.RunOptions(device="tpu")

    def test_a_precision_is_taken_where_the_cpu_runs_it_and_is_recorded(self):
        self.assertEqual(c2g2.kernel_precision("fp32"), "fp32")
        bf16 = c2g2.kernel_precision("bf16")
        self.assertIn(bf16, ("bf16", "fp32"))
        s = self.session()
        take, _ = s.generate(options=c2g2.RunOptions(sampler="ddim", steps=2, threads=1, precision="bf16"))
        self.assertEqual(take.provenance("precision"), bf16)
        s.configure(sampler="ddim", steps=2, threads=1, precision="fp32")
        self.assertEqual(s.generate()[0].provenance("precision"), "fp32")
        with self.assertRaises(ValueError):
            c2g2.RunOptions(precision="fp16")


class LiveStream(pack_tests("C2G2_DEFAULT_MODEL", 3.0)):
    def test_chunks_in_poses_out_and_the_future_refused(self):
        whole = c2g2.Stream(self.model, lookahead=0.2, steps=3, threads=1)
        whole.push(self.speech)
        whole.end_speech()
        whole.process()
        self.assertTrue(whole.finished)
        self.assertEqual(whole.frames_ready, 45)  # 3 s at 15 fps
        events = whole.events()
        self.assertEqual({kind for kind, _ in events}, {"stroke", "speech_onset"})
        # A streamed pose on a character, as a game thread puts each one on.
        mannequin = c2g2.Character.mannequin()
        live = c2g2.PoseRetargeter(mannequin)
        rotations, translations = live.apply(whole.read_frame(10))
        self.assertEqual(len(rotations), live.joint_count)
        self.assertEqual(len(translations), live.joint_count)
        for q in rotations:
            self.assertAlmostEqual(sum(v * v for v in q), 1.0, places=5)
        with self.assertRaises(c2g2.C2g2Error):
            live.apply(whole.read_frame(10)[:-1])
        # The pose captured back as directions retargets onto the same pose (a pin from what an animator posed).
        captured = live.capture(rotations, self.model.pose_dim)
        self.assertEqual(len(captured), self.model.pose_dim)
        again, _ = live.apply(captured)
        spine = mannequin.find_joint("spine")
        self.assertGreater(abs(sum(a * b for a, b in zip(again[spine], rotations[spine]))), 1 - 1e-6)
        with self.assertRaisesRegex(c2g2.C2g2Error, "joints, so 4 x"):
            live.capture(rotations[:-1])
        self.assertEqual(whole.events(), [])

        chunked = c2g2.Stream(self.model, lookahead=0.2, steps=3, threads=1)
        self.assertAlmostEqual(chunked.latency, 0.2)  # the look-ahead, longer than the hop
        self.assertGreater(chunked.playback_delay, chunked.latency + 1 / 15)  # a frame and the compute more
        for at in range(0, len(self.speech), 320):  # 20 ms chunks
            chunked.push(self.speech[at:at + 320])
            chunked.process()
        ready = chunked.frames_ready
        self.assertGreater(ready, 30)
        with self.assertRaises(c2g2.NotReadyError) as caught:
            chunked.read_frame(ready)
        self.assertIn("not ready yet", str(caught.exception))
        chunked.end_speech()
        chunked.process()
        self.assertEqual([chunked.read_frame(f) for f in range(45)], [whole.read_frame(f) for f in range(45)])
        # Two characters computed in one call, as one batch: the motion each gives alone.
        pair = [c2g2.Stream(self.model, lookahead=0.2, steps=3, threads=1) for _ in range(2)]
        hops = 0
        for at in range(0, len(self.speech), 1600):
            for live_stream in pair:
                live_stream.push(self.speech[at:at + 1600])
            hops += c2g2.Stream.process_all(pair)
        for live_stream in pair:
            live_stream.end_speech()
        hops += c2g2.Stream.process_all(pair)
        self.assertGreater(hops, 0)
        for live_stream in pair:
            self.assertEqual([live_stream.read_frame(f) for f in range(45)], [whole.read_frame(f) for f in range(45)])
        with self.assertRaisesRegex(c2g2.C2g2Error, "listed twice"):
            c2g2.Stream.process_all([pair[0], pair[0]])
        self.assertEqual(len(chunked.read_time(1.5)), self.model.pose_dim)

        keyed = c2g2.Stream(self.model, lookahead=0.2, steps=3, threads=1)
        raised = [0.0, 0.6, 0.8] * (self.model.pose_dim // 3)
        keyed.insert_keyframe(1.0, raised)
        keyed.push(self.speech)
        keyed.end_speech()
        keyed.process()
        for got, want in zip(keyed.read_frame(15), raised):
            self.assertAlmostEqual(got, want, places=5)
        with self.assertRaises(c2g2.C2g2Error):
            keyed.insert_keyframe(1.0, raised)  # already given out

        # A line that starts from the pose the character holds.
        started = c2g2.Stream(self.model, lookahead=0.2, steps=3, threads=1)
        started.start_from(raised)
        self.assertEqual(started.frames_ready, 1)
        started.push(self.speech)
        started.end_speech()
        started.process()
        for got, want in zip(started.read_frame(0), raised):
            self.assertAlmostEqual(got, want, places=5)
        with self.assertRaises(c2g2.C2g2Error) as caught:
            started.start_from(raised)
        self.assertIn("reset()", str(caught.exception))

        with self.assertRaises(c2g2.C2g2Error) as caught:
            c2g2.Stream(self.model, lookahead=5.0)
        self.assertIn("lookahead 5 s is outside", str(caught.exception))

    def test_real_length_frames_from_a_speaker_reference(self):
        reference = c2g2.Character.mannequin(with_mesh=False).speaker_reference(self.model)
        stream = c2g2.Stream(self.model, lookahead=0.2, steps=3, threads=1)
        with self.assertRaises(c2g2.C2g2Error) as caught:
            stream.set_reference(reference[:-1])
        self.assertIn("126", str(caught.exception))
        stream.set_reference(reference)
        stream.push(self.speech)
        stream.end_speech()
        stream.process()
        real = [stream.read_frame_real(f) for f in range(stream.frames_ready)]
        self.assertEqual(len(real), 45)
        # Bones of about the reference's lengths (the pack bounds them to a ratio of 1.25), none NaN.
        wanted = [math.sqrt(sum(v * v for v in reference[3 * b:3 * b + 3])) for b in range(42)]
        for frame in real:
            for b in range(42):
                length = math.sqrt(sum(v * v for v in frame[3 * b:3 * b + 3]))
                self.assertLessEqual(length, wanted[b] * 1.25 + 1e-6)
                self.assertGreaterEqual(length, wanted[b] / 1.25 - 1e-6)
        between = stream.read_time_real(0.5)
        for got, a, b in zip(between, real[7], real[8]):
            self.assertAlmostEqual(got, 0.5 * a + 0.5 * b, places=5)
        with self.assertRaises(c2g2.NotReadyError):
            stream.read_frame_real(45)
        with self.assertRaises(c2g2.C2g2Error) as caught:
            stream.set_reference(reference)
        self.assertIn("reset() first", str(caught.exception))

        # The same speaker from a real-length motion and from its file; reset() keeps it, None removes it.
        speaker = c2g2.Motion.create("ted_expressive", reference, 1, representation=c2g2.REAL_LENGTH)
        with tempfile.TemporaryDirectory() as work:
            path = os.path.join(work, "speaker.json")
            speaker.write(path)
            for give in (lambda: stream.set_reference_from_motion(speaker), lambda: stream.set_reference_file(path)):
                stream.reset()
                give()
                stream.push(self.speech)
                stream.end_speech()
                stream.process()
                self.assertEqual([stream.read_frame_real(f) for f in range(45)], real)
        stream.reset()
        stream.set_reference(None)
        stream.push(self.speech)
        stream.process()
        with self.assertRaises(c2g2.C2g2Error) as caught:
            stream.read_frame_real(0)
        self.assertIn("no reference set", str(caught.exception))


if __name__ == "__main__":
    unittest.main()
