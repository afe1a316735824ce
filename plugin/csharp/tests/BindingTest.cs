// BindingTest: the C# binding against libc2g2 on the built-in model, under Mono.
//   mono BindingTest.exe MODEL_DIR REFERENCE_TAKE_PROGRAM WORK_DIR
// libc2g2.so must be on the loader's path (LD_LIBRARY_PATH). The take,
// the retargeted poses and the exported glb are compared with what the same
// calls give in C (tests/csharp/reference_take.c); errors, callbacks, streams
// and the handles' lifetimes are checked on their own.
using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Runtime.CompilerServices;
using System.Text;
using System.Threading;
using C2g2.Interop;

namespace C2g2.Tests
{
    internal static class BindingTest
    {
        static TestHarness t;
        static string modelDir, referenceProgram, work;

        static int Main(string[] args)
        {
            if (args.Length != 3)
            {
                Console.Error.WriteLine("usage: BindingTest MODEL_DIR REFERENCE_TAKE_PROGRAM WORK_DIR");
                return 2;
            }
            modelDir = args[0];
            referenceProgram = args[1];
            work = args[2];
            if (Directory.Exists(work)) Directory.Delete(work, true);  // no results of an earlier build
            Directory.CreateDirectory(work);
            t = new TestHarness();
            t.Run("version and ABI", VersionAndAbi);
            t.Run("errors throw with the status and the library's message", Errors);
            t.Run("the last error message is per thread", PerThreadMessages);
            t.Run("strings and paths are UTF-8", Utf8Paths);
            t.Run("motions round-trip through both formats", MotionRoundTrip);
            t.Run("disposed objects throw ObjectDisposedException", DisposedObjects);
            t.Run("models load from a folder, from memory and from a source", ModelLoading);
            t.Run("speech from samples, a file and encoded bytes is the same", Speech);
            t.Run("the take equals the C library's", TakeEqualsC);
            t.Run("retargeted poses, a pose retargeter and the glb equal the C library's", PosesEqualC);
            t.Run("progress callbacks count steps and cancel", ProgressAndCancel);
            t.Run("Cancel from another thread stops the run", CancelFromAnotherThread);
            t.Run("the log callback receives warnings", LogCallback);
            t.Run("keyframe pins", Pins);
            t.Run("a live stream processed by the caller", LiveStream);
            t.Run("a live stream with its own worker thread", LiveStreamWorker);
            t.Run("a live stream's real-length frames from a speaker reference", LiveStreamRealLength);
            t.Run("characters, maps, presets and export", CharactersAndExport);
            t.Run("humanoid poses for engines", HumanoidPoses);
            return t.Finish();
        }

        // ---- Inputs ---------------------------------------------------------

        /// <summary>A gliding tone whose loudness pulses at syllable rate, 16 kHz mono.</summary>
        static float[] MakeSpeech(double seconds)
        {
            var s = new float[(int)(seconds * 16000)];
            for (int i = 0; i < s.Length; ++i)
            {
                double time = i / 16000.0;
                double envelope = 0.5 + 0.5 * Math.Sin(2 * Math.PI * 4.0 * time);
                s[i] = (float)(0.3 * envelope * Math.Sin(2 * Math.PI * (140.0 + 40.0 * Math.Sin(time)) * time));
            }
            return s;
        }

        /// <summary>A 32-bit float WAV file of mono samples.</summary>
        static byte[] FloatWav(float[] samples, int sampleRate)
        {
            using (var stream = new MemoryStream())
            using (var w = new BinaryWriter(stream))
            {
                int data = samples.Length * 4;
                w.Write(Encoding.ASCII.GetBytes("RIFF"));
                w.Write(36 + data);
                w.Write(Encoding.ASCII.GetBytes("WAVEfmt "));
                w.Write(16);
                w.Write((short)3);  // IEEE float
                w.Write((short)1);
                w.Write(sampleRate);
                w.Write(sampleRate * 4);
                w.Write((short)4);
                w.Write((short)32);
                w.Write(Encoding.ASCII.GetBytes("data"));
                w.Write(data);
                foreach (float v in samples) w.Write(v);
                w.Flush();
                return stream.ToArray();
            }
        }

        static readonly float[] SpeechSamples = MakeSpeech(4.0);

        static string SpeechWav()
        {
            string path = Path.Combine(work, "speech.wav");
            if (!File.Exists(path)) File.WriteAllBytes(path, FloatWav(SpeechSamples, 16000));
            return path;
        }

        /// <summary>Every bone pointing down, swaying sideways: a valid unit TED Expressive motion.</summary>
        static Motion SwayingMotion(int frames)
        {
            var dirs = new float[frames * 126];
            for (int f = 0; f < frames; ++f)
            {
                float a = 0.3f * (float)Math.Sin(0.4 * f);
                for (int b = 0; b < 42; ++b)
                {
                    dirs[f * 126 + 3 * b] = (float)Math.Sin(a);
                    dirs[f * 126 + 3 * b + 1] = (float)Math.Cos(a);
                }
            }
            return Motion.Create("ted_expressive", dirs, frames);
        }

        static Session FastSession(Model model, ulong seed)
        {
            return new Session(model).Configure(new RunOptions { Sampler = Sampler.Ddim, Steps = 6, Seed = seed, Threads = 1 });
        }

        static bool SameFloats(float[] a, float[] b)
        {
            return a.Length == b.Length && a.SequenceEqual(b);
        }

        static void CheckUnitQuaternions(float[] rotations, string what)
        {
            for (int j = 0; j < rotations.Length / 4; ++j)
            {
                double n = 0;
                for (int k = 0; k < 4; ++k) n += rotations[4 * j + k] * rotations[4 * j + k];
                if (Math.Abs(Math.Sqrt(n) - 1.0) > 1e-4)
                {
                    t.Fail(what + ": joint " + j + " has a quaternion of norm " + Math.Sqrt(n));
                    return;
                }
            }
        }

        // ---- Cases ----------------------------------------------------------

        static void VersionAndAbi()
        {
            Library.EnsureCompatible();
            t.Equal("0.1.0", Library.Version, "version");
            t.Equal(1000, Library.VersionNumber, "version number");
            t.Equal(Library.BindingAbiVersion, Library.AbiVersion, "ABI version");
            t.Equal("invalid argument", Library.StatusString(Status.InvalidArgument), "status string");
            Isa kernels = Library.KernelIsa();
            t.Check(kernels == Isa.Avx512 || kernels == Isa.Avx2 || kernels == Isa.Portable, "the kernels' ISA: " + kernels);
            t.Equal(Isa.Portable, Library.KernelIsa(Isa.Portable), "a portable cap");
        }

        static void Errors()
        {
            var e = t.Throws<C2g2Exception>(() => Model.Load("/nonexistent/pack.c2g2"), "a missing pack");
            if (e != null)
            {
                t.Equal(Status.Io, e.Status, "status of a missing pack");
                t.Check(e.Message.Contains("/nonexistent/pack.c2g2"), "the message names the pack: " + e.Message);
            }
            e = t.Throws<C2g2Exception>(() => Character.Load(Path.Combine(work, "no_such_hero.glb")), "a missing character");
            if (e != null) t.Check(e.Message.Contains("no_such_hero.glb"), "the message names the file: " + e.Message);
            e = t.Throws<C2g2Exception>(() => Motion.Create("ted_expressive", new float[5], 1), "a short motion");
            if (e != null)
            {
                t.Equal(Status.InvalidArgument, e.Status, "status of a short motion");
                t.Check(e.Message.Contains("count"), "the message names the count: " + e.Message);
            }
            string bad = Path.Combine(work, "broken.c2m");
            File.WriteAllBytes(bad, new byte[] { 1, 2, 3 });
            e = t.Throws<C2g2Exception>(() => Motion.Read(bad), "a malformed motion");
            if (e != null) t.Check(e.Message.Contains("broken.c2m"), "the message names the file: " + e.Message);
            t.Throws<ArgumentException>(() => Motion.Read("nul\0inside"), "a string with a NUL");
        }

        static void PerThreadMessages()
        {
            t.Throws<C2g2Exception>(() => Model.Load("/nonexistent/main_thread_pack"), "a failing call");
            string other = null;
            var thread = new Thread(() => other = Utf8.FromNative(NativeMethods.c2g2_last_error_message()));
            thread.Start();
            thread.Join();
            t.Equal("", other, "another thread's last error message");
            t.Check(Utf8.FromNative(NativeMethods.c2g2_last_error_message()).Contains("main_thread_pack"),
                    "this thread's message is kept");
        }

        static void Utf8Paths()
        {
            string dir = Path.Combine(work, "ünïcödé 日本");
            Directory.CreateDirectory(dir);
            string path = Path.Combine(dir, "täke.json");
            using (var m = SwayingMotion(6))
            {
                m.Write(path);
                t.Check(File.Exists(path), "the file has the UTF-8 name");
                using (var back = Motion.Read(path)) t.Check(SameFloats(m.Dirs(), back.Dirs()), "read back");
            }
            var e = t.Throws<C2g2Exception>(() => Motion.Read(Path.Combine(dir, "ñö.c2m")), "a missing UTF-8 path");
            if (e != null) t.Check(e.Message.Contains("ünïcödé 日本") && e.Message.Contains("ñö.c2m"), "the message: " + e.Message);
        }

        static void MotionRoundTrip()
        {
            using (var m = SwayingMotion(20))
            {
                t.Equal(20L, m.FrameCount, "frames");
                t.Equal(42, m.BoneCount, "bones");
                t.Equal("ted_expressive", m.Skeleton, "skeleton");
                t.Equal(Representation.Unit, m.Representation, "representation");
                t.Equal(15.0, m.Fps, "fps");
                t.Equal(20 * 126, m.Dirs().Length, "dirs");
                t.Equal(m.JointCount, m.JointParents().Length, "parents");
                t.Equal(-1, m.JointParents()[0], "the root's parent");
                t.Equal(20 * 3 * m.JointCount, m.JointPositions().Length, "joint positions");
                foreach (MotionFormat format in new[] { MotionFormat.Json, MotionFormat.C2m })
                    using (var back = Motion.Decode(m.Encode(format), format))
                        t.Check(SameFloats(m.Dirs(), back.Dirs()), "decoded " + format);
                string path = Path.Combine(work, "sway.c2m");
                m.Write(path);
                using (var back = Motion.Read(path)) t.Check(SameFloats(m.Dirs(), back.Dirs()), "read from .c2m");
                var e = t.Throws<C2g2Exception>(() => m.Provenance("no_such_key"), "a missing provenance key");
                if (e != null) t.Check(e.Message.Contains("no_such_key"), "the message names the key: " + e.Message);
            }
        }

        static void DisposedObjects()
        {
            var m = SwayingMotion(3);
            m.Dispose();
            m.Dispose();  // twice is fine
            t.Check(m.IsDisposed, "IsDisposed");
            var e = t.Throws<ObjectDisposedException>(() => { var unused = m.FrameCount; }, "a disposed motion");
            if (e != null) t.Check(e.Message.Contains("Motion is disposed"), "the message: " + e.Message);
            // Objects may go in any order: the session keeps its model, the clip its character.
            var model = Model.Load(modelDir);
            var session = FastSession(model, 1);
            model.Dispose();
            session.SetSpeechSamples(MakeSpeech(1.0));
            using (var take = session.Generate()) t.Check(take.Unit.FrameCount > 0, "a session outlives its model's object");
            session.Dispose();
            var mannequin = Character.Mannequin(false);
            var motion = SwayingMotion(5);
            var clip = mannequin.Retarget(motion);
            mannequin.Dispose();
            motion.Dispose();
            t.Equal(5L, clip.FrameCount, "a clip outlives its character's object");
            clip.Dispose();
        }

        sealed class FolderSource : IModelFileSource
        {
            public string Folder;
            public bool FailReads;

            public long GetSize(string name)
            {
                var info = new FileInfo(Path.Combine(Folder, name));
                return info.Exists ? info.Length : -1;
            }

            public int Read(string name, long offset, byte[] buffer, int count)
            {
                if (FailReads) throw new IOException("the pak file is gone");
                using (var f = File.OpenRead(Path.Combine(Folder, name)))
                {
                    f.Seek(offset, SeekOrigin.Begin);
                    int done = 0, got;
                    while (done < count && (got = f.Read(buffer, done, count - done)) > 0) done += got;
                    return done;
                }
            }
        }

        static void ModelLoading()
        {
            using (var model = Model.Load(modelDir))
            {
                t.Equal("ted_expressive", model.Skeleton, "skeleton");
                t.Equal(126, model.PoseDim, "pose dim");
                t.Equal(15.0, model.Fps, "fps");
                t.Equal(4, model.SeedFrameCount, "seed frames");
                t.Check(model.HasSpeakerDecoder, "the built-in model has the speaker decoder");
                t.Check(model.ParameterCount > 0, "parameters");
                t.Check(model.GuidanceScale >= 0, "guidance");
                t.Check(model.ManifestJson.Contains("\"" + model.Name + "\""), "the manifest names the pack");
                var limits = model.GetOptionLimits();
                t.Check(limits.MaxDdimSteps > 0 && limits.DefaultDdimSteps <= limits.MaxDdimSteps, "DDIM step limits");
                t.Check(limits.MaxThreads > 0, "thread limit");
                t.Check(limits.MinPinRadius <= limits.DefaultPinRadius && limits.DefaultPinRadius <= limits.MaxPinRadius, "pin radius");
                t.Equal(model.GuidanceScale, limits.DefaultGuidanceScale, "the default guidance is the model's");

                byte[] manifest = File.ReadAllBytes(Path.Combine(modelDir, "manifest.json"));
                byte[] weights = File.ReadAllBytes(Path.Combine(modelDir, "weights.safetensors"));
                using (var fromMemory = Model.FromMemory(manifest, weights, "in memory"))
                {
                    t.Equal(model.Name, fromMemory.Name, "name from memory");
                    t.Equal(model.ParameterCount, fromMemory.ParameterCount, "parameters from memory");
                }
                using (var fromSource = Model.FromSource(new FolderSource { Folder = modelDir }, "a folder source"))
                {
                    t.Equal(model.Name, fromSource.Name, "name from a source");
                    t.Equal(model.ParameterCount, fromSource.ParameterCount, "parameters from a source");
                }
                var e = t.Throws<C2g2Exception>(() => Model.FromSource(new FolderSource { Folder = modelDir, FailReads = true }, "broken pak"),
                                                "a source that throws");
                if (e != null)
                {
                    t.Check(e.InnerException is IOException, "the source's exception is the inner exception");
                    t.Check(e.Message.Contains("the pak file is gone"), "the message: " + e.Message);
                }
                e = t.Throws<C2g2Exception>(() => Model.FromSource(new FolderSource { Folder = Path.Combine(work, "nothing") }, "empty pak"),
                                            "a source without the files");
                if (e != null) t.Check(e.Message.Contains("manifest.json"), "the message names the file: " + e.Message);
            }
        }

        static void Speech()
        {
            using (var model = Model.Load(modelDir))
            using (var session = new Session(model))
            {
                session.SetSpeechSamples(SpeechSamples);
                float[] fromSamples = session.CopySpeech();
                t.Equal((long)SpeechSamples.Length, session.SpeechSampleCount, "samples at 16 kHz");
                t.Check(SameFloats(SpeechSamples, fromSamples), "16 kHz mono samples are kept as they are");
                t.Check(session.TakeFrameCount >= 60, "frames of a 4 s take at 15 fps: " + session.TakeFrameCount);
                session.SetSpeechFile(SpeechWav());
                t.Check(SameFloats(fromSamples, session.CopySpeech()), "the same speech from a float WAV file");
                session.SetSpeechEncoded(File.ReadAllBytes(SpeechWav()));
                t.Check(SameFloats(fromSamples, session.CopySpeech()), "the same speech from encoded bytes");
                var stereo = new float[2 * 8000];
                for (int i = 0; i < 8000; ++i) stereo[2 * i] = stereo[2 * i + 1] = SpeechSamples[2 * i];
                session.SetSpeechSamples(stereo, 8000, 2);
                t.Equal(16000L, session.SpeechSampleCount, "8 kHz stereo brought to 16 kHz mono");
                double[] onsets = Library.DetectOnsets(SpeechSamples);
                t.Check(onsets.Length > 0, "onsets found");
                for (int i = 1; i < onsets.Length; ++i) t.Check(onsets[i] > onsets[i - 1], "onsets ascend");
            }
        }

        /// <summary>The C library's results for the same calls (reference_take), once.</summary>
        static string ReferenceDir()
        {
            string dir = Path.Combine(work, "reference");
            if (File.Exists(Path.Combine(dir, "poses.txt"))) return dir;
            Directory.CreateDirectory(dir);
            var info = new ProcessStartInfo(referenceProgram, "\"" + modelDir + "\" \"" + SpeechWav() + "\" \"" + dir + "\"")
            {
                UseShellExecute = false,
            };
            using (var p = Process.Start(info))
            {
                p.WaitForExit();
                if (p.ExitCode != 0) throw new Exception(referenceProgram + " exited with " + p.ExitCode);
            }
            return dir;
        }

        /// <summary>The binding's take of the same calls as reference_take.</summary>
        static void BindingTake(Model model, out Take take, out Take edited)
        {
            using (var mannequin = Character.Mannequin())
            using (var session = new Session(model))
            {
                session.SetSpeechFile(SpeechWav());
                session.SetReference(mannequin.SpeakerReference(model));
                var options = new RunOptions { Sampler = Sampler.Ddim, Steps = 6, Seed = 11, Threads = 1 };
                take = session.Generate(options);
                options.Seed = 12;
                edited = session.Inbetween(take.Unit, 12, 24, options);
                t.Equal(session.TakeFrameCount, take.Unit.FrameCount, "the take covers the speech");
            }
        }

        static void TakeEqualsC()
        {
            string reference = ReferenceDir();
            using (var model = Model.Load(modelDir))
            {
                Take take, edited;
                BindingTake(model, out take, out edited);
                using (take)
                using (edited)
                using (var unit = Motion.Read(Path.Combine(reference, "unit.c2m")))
                using (var real = Motion.Read(Path.Combine(reference, "real.c2m")))
                using (var inbetween = Motion.Read(Path.Combine(reference, "inbetween.c2m")))
                {
                    t.Equal(unit.FrameCount, take.Unit.FrameCount, "frames");
                    t.Check(SameFloats(unit.Dirs(), take.Unit.Dirs()), "the unit take equals C's");
                    double[] strokes = take.Unit.Strokes();
                    t.Check(strokes.Length > 0, "strokes found");
                    for (int i = 1; i < strokes.Length; ++i) t.Check(strokes[i] > strokes[i - 1], "strokes ascend");
                    t.Check(take.RealLength != null, "a real-length take with a reference");
                    if (take.RealLength != null)
                    {
                        t.Equal(Representation.RealLength, take.RealLength.Representation, "representation");
                        t.Check(SameFloats(real.Dirs(), take.RealLength.Dirs()), "the real-length take equals C's");
                    }
                    t.Check(SameFloats(inbetween.Dirs(), edited.Unit.Dirs()), "the in-between equals C's");
                    float[] before = take.Unit.Dirs(), after = edited.Unit.Dirs();
                    t.Check(SameFloats(before.Take(8 * 126).ToArray(), after.Take(8 * 126).ToArray()),
                            "frames well before the interval are kept");
                    t.Check(!SameFloats(before, after), "the interval changed");
                    t.Equal("ddim", take.Unit.Provenance("sampler"), "provenance");
                }
            }
        }

        static float[] ParseFloats(string line)
        {
            return line.Split((char[])null, StringSplitOptions.RemoveEmptyEntries)
                       .Select(v => float.Parse(v, NumberStyles.Float, CultureInfo.InvariantCulture)).ToArray();
        }

        static void PosesEqualC()
        {
            string reference = ReferenceDir();
            string[] lines = File.ReadAllLines(Path.Combine(reference, "poses.txt"));
            using (var model = Model.Load(modelDir))
            using (var mannequin = Character.Mannequin())
            {
                Take take, edited;
                BindingTake(model, out take, out edited);
                edited.Dispose();
                using (take)
                using (var clip = mannequin.Retarget(take.Unit, mask: "upper"))
                {
                    string[] head = lines[0].Split(' ');
                    t.Equal(long.Parse(head[1]), clip.FrameCount, "clip frames");
                    t.Equal(int.Parse(head[2]), clip.JointCount, "clip joints");
                    t.Equal(double.Parse(head[3], CultureInfo.InvariantCulture), clip.Duration, "clip duration");
                    t.Equal(take.Unit.FrameCount, clip.FrameCount, "the clip has the take's frames");
                    t.Equal((clip.FrameCount - 1) / clip.Fps, clip.Duration, "duration");
                    t.Equal(mannequin.JointCount, clip.JointCount, "the clip has the character's joints");
                    var pose = new Pose(clip.JointCount);
                    int compared = 0;
                    for (int i = 1; i + 2 < lines.Length; i += 3)
                    {
                        string[] w = lines[i].Split(' ');
                        float[] rotations = ParseFloats(lines[i + 1]), translations = ParseFloats(lines[i + 2]);
                        if (w[0] == "pose")
                        {
                            double time = double.Parse(w[2], CultureInfo.InvariantCulture);
                            clip.SamplePose(time, w[1] == "loop" ? Playback.Loop : Playback.Clamp, pose);
                        }
                        else
                        {
                            float[] dirs = take.Unit.Dirs().Skip(int.Parse(w[1]) * model.PoseDim).Take(model.PoseDim).ToArray();
                            using (var retargeter = new PoseRetargeter(mannequin, mask: "upper")) retargeter.Apply(dirs, pose);
                        }
                        t.Check(SameFloats(rotations, pose.Rotations), lines[i] + ": the rotations equal C's");
                        t.Check(SameFloats(translations, pose.Translations), lines[i] + ": the translations equal C's");
                        CheckUnitQuaternions(pose.Rotations, lines[i]);
                        ++compared;
                    }
                    t.Check(compared > 10, "poses compared: " + compared);
                    // Frame times give the frames themselves; the allocation-free overloads agree.
                    for (long f = 0; f < clip.FrameCount; f += 7)
                    {
                        var a = clip.SamplePose(f / clip.Fps);
                        var rotations = new float[4 * clip.JointCount];
                        clip.SamplePose(f / clip.Fps, Playback.Clamp, rotations, null);
                        t.Check(SameFloats(a.Rotations, rotations), "frame " + f + ": the same pose into caller arrays");
                        CheckUnitQuaternions(a.Rotations, "frame " + f);
                    }
                    t.Throws<ArgumentException>(() => clip.SamplePose(0, Playback.Clamp, new float[3], null), "a short buffer");

                    byte[] expected = File.ReadAllBytes(Path.Combine(reference, "clip.glb"));
                    byte[] glb = clip.EncodeGlb("talking");
                    t.Equal(Encoding.ASCII.GetString(glb, 0, 4), "glTF", "glb magic");
                    t.Check(expected.SequenceEqual(glb), "the encoded glb equals C's export");
                    string exported = Path.Combine(work, "talking.glb");
                    clip.Export(exported, "talking");
                    t.Check(expected.SequenceEqual(File.ReadAllBytes(exported)), "the exported glb equals C's");
                    using (var back = Character.FromGlb(glb, "exported"))
                    {
                        t.Equal("talking", string.Join(",", back.ClipNames()), "the exported animation");
                        t.Equal(string.Join(",", mannequin.JointNames()), string.Join(",", back.JointNames()), "the exported joints");
                    }
                }
            }
        }

        static void ProgressAndCancel()
        {
            using (var model = Model.Load(modelDir))
            using (var session = FastSession(model, 3))
            {
                session.SetSpeechSamples(MakeSpeech(2.0));
                long calls = 0, lastDone = -1, lastTotal = -1;
                session.SetProgress((done, total) =>
                {
                    ++calls;
                    lastDone = done;
                    lastTotal = total;
                    return false;
                });
                using (session.Generate()) { }
                t.Check(calls > 0, "the progress callback ran");
                t.Equal(lastTotal, lastDone, "the last report is the whole run");

                session.SetProgress((done, total) => done >= 2);
                var e = t.Throws<CancelledException>(() => session.Generate(), "a callback that returns true");
                if (e != null) t.Equal(Status.Cancelled, e.Status, "status");

                session.SetProgress((done, total) => { throw new InvalidOperationException("the game quit"); });
                e = t.Throws<CancelledException>(() => session.Generate(), "a callback that throws");
                if (e != null)
                {
                    t.Check(e.InnerException is InvalidOperationException, "the callback's exception is the inner exception");
                    t.Check(e.Message.Contains("the game quit"), "the message: " + e.Message);
                }

                session.SetProgress(null);
                using (var take = session.Generate()) t.Check(take.Unit.FrameCount > 0, "runs go on after a cancel");
                using (var take = session.Generate(new RunOptions { Isa = Isa.Portable, Steps = 2 }))
                    t.Check(take.Unit.Provenance("kernels").Length > 0, "a run capped to portable kernels records them: " +
                            take.Unit.Provenance("kernels"));
                session.Configure(new RunOptions { Isa = Isa.Avx2 });
                using (var take = session.Generate(new RunOptions { Steps = 2 }))
                    t.Equal("cpu", take.Unit.Provenance("device"), "the device a run used");
                try
                {
                    using (var take = session.Generate(new RunOptions { Device = Device.Cuda, Steps = 2 }))
                        t.Equal("cuda", take.Unit.Provenance("device"), "a GPU run");
                }
                catch (C2g2Exception ex)
                {
                    t.Check(ex.Message.Contains("CUDA is not available"), "no CUDA here, said so: " + ex.Message);
                }
            }
        }

        static void CancelFromAnotherThread()
        {
            using (var model = Model.Load(modelDir))
            using (var session = new Session(model).Configure(new RunOptions { Sampler = Sampler.Ddim, Steps = 40, Seed = 3, Threads = 1 }))
            {
                session.SetSpeechSamples(MakeSpeech(2.0));
                long reports = 0, afterCancel = 0;
                bool cancelled = false;
                session.SetProgress((done, total) =>
                {
                    ++reports;
                    if (cancelled) ++afterCancel;
                    if (done == 3)
                    {
                        var canceller = new Thread(() => session.Cancel());
                        canceller.Start();
                        canceller.Join();
                        cancelled = true;
                    }
                    return false;
                });
                t.Throws<CancelledException>(() => session.Generate(), "a run cancelled from another thread");
                t.Check(afterCancel <= 1, "stopped within one step, " + afterCancel + " reports after the cancel");
                t.Check(reports < 40, "the run did not finish: " + reports + " reports");
                session.Cancel();  // between runs: does nothing
                session.SetProgress(null);
                using (var take = session.Generate(new RunOptions { Steps = 2 })) t.Check(take.Unit.FrameCount > 0, "a later run");
            }
        }

        static void LogCallback()
        {
            var messages = new List<string>();
            Library.SetLogCallback((level, message) =>
            {
                lock (messages) messages.Add(level + ": " + message);
            });
            try
            {
                using (var model = Model.Load(modelDir))
                using (var session = new Session(model))
                {
                    var loud = MakeSpeech(1.0).Select(v => v * 10).ToArray();
                    session.SetSpeechSamples(loud);
                }
            }
            finally
            {
                Library.SetLogCallback(null);
            }
            t.Check(messages.Any(m => m.StartsWith("Warning: ")), "a warning about the clipped speech: " + string.Join(" | ", messages));
        }

        static void Pins()
        {
            using (var model = Model.Load(modelDir))
            using (var session = FastSession(model, 5))
            {
                session.SetSpeechSamples(SpeechSamples);
                using (var take = session.Generate())
                {
                    float[] pose = take.Unit.Dirs().Skip(10 * 126).Take(126).ToArray();
                    session.SetPin(30, pose);
                    session.SetPin(45, take.Unit, 20);
                    t.Equal("30,45", string.Join(",", session.PinFrames()), "pinned frames");
                    session.SetPinRadius(4);
                    using (var pinned = session.Generate(new RunOptions { Seed = 6 }))
                    {
                        float[] at30 = pinned.Unit.Dirs().Skip(30 * 126).Take(126).ToArray();
                        double worst = 0;
                        for (int i = 0; i < 126; ++i) worst = Math.Max(worst, Math.Abs(at30[i] - pose[i]));
                        t.Check(worst < 1e-4, "the take passes through the pin (" + worst + ")");
                    }
                    session.RemovePin(45);
                    t.Equal("30", string.Join(",", session.PinFrames()), "after RemovePin");
                    var e = t.Throws<C2g2Exception>(() => session.RemovePin(99), "removing a pin that is not there");
                    if (e != null) t.Equal(Status.InvalidArgument, e.Status, "status");
                    session.ClearPins();
                    t.Equal(0, session.PinFrames().Length, "after ClearPins");
                    session.SetSeedPoses(take.Unit);
                    session.SetSeedPoses((float[])null);
                }
            }
        }

        static void LiveStream()
        {
            using (var model = Model.Load(modelDir))
            using (var stream = new GestureStream(model, new StreamOptions { Steps = 2, Seed = 3, HopFrames = 4 }))
            using (var mannequin = Character.Mannequin(false))
            using (var retargeter = new PoseRetargeter(mannequin))
            {
                var ready = new List<long>();
                stream.SetReadyCallback(frames => ready.Add(frames));
                t.Check(stream.LatencySeconds > 0, "latency");
                t.Check(stream.PlaybackDelaySeconds > stream.LatencySeconds + 1.0 / 15, "playback delay");
                t.Throws<NotReadyException>(() => stream.ReadFrame(0), "a frame before any speech");
                float[] speech = MakeSpeech(3.0);
                for (int at = 0; at < speech.Length; at += 1600)
                {
                    var chunk = new float[Math.Min(1600, speech.Length - at)];
                    Array.Copy(speech, at, chunk, 0, chunk.Length);
                    stream.Push(chunk);
                    stream.Process();
                }
                long midway = stream.FramesReady;
                t.Check(midway > 0, "frames ready while the speech arrives");
                t.Equal(126, stream.ReadFrame(0).Length, "a pose");
                t.Check(!stream.TryReadTime(100.0, new float[126]), "TryReadTime of a pose not computed yet");
                stream.EndSpeech();
                while (!stream.Finished) stream.Process();
                t.Check(stream.FramesReady >= 45, "every frame of the speech: " + stream.FramesReady);
                t.Check(ready.Count > 0 && ready.Last() == stream.FramesReady, "the ready callback saw every hop");
                var pose = new float[126];
                t.Check(stream.TryReadTime(1.5, pose), "TryReadTime of a pose ready");
                var onMannequin = retargeter.Apply(pose);
                CheckUnitQuaternions(onMannequin.Rotations, "a live pose on the mannequin");
                float[] captured = retargeter.Capture(onMannequin.Rotations, model.PoseDim);
                t.Equal(126, captured.Length, "a captured pose");
                var again = retargeter.Apply(captured).Rotations;
                int spine = mannequin.FindJoint("spine");
                double dot = 0;
                for (int k = 0; k < 4; ++k) dot += again[4 * spine + k] * onMannequin.Rotations[4 * spine + k];
                t.Check(Math.Abs(dot) > 1 - 1e-6, "the captured pose retargets back: " + dot);
                t.Throws<C2g2Exception>(() => retargeter.Capture(new float[8]), "a capture of two rotations");
                foreach (var e in stream.Events())
                    t.Check(e.Kind == StreamEventKind.Stroke || e.Kind == StreamEventKind.SpeechOnset, "event kind " + e.Kind);
                t.Throws<C2g2Exception>(() => stream.Push(new float[10]), "pushing after the end");
                // Two more characters computed in one call: the motion this stream gave alone.
                using (var a = new GestureStream(model, new StreamOptions { Steps = 2, Seed = 3, HopFrames = 4 }))
                using (var b = new GestureStream(model, new StreamOptions { Steps = 2, Seed = 3, HopFrames = 4 }))
                {
                    long hops = 0;
                    for (int at = 0; at < speech.Length; at += 1600)
                    {
                        var chunk = new float[Math.Min(1600, speech.Length - at)];
                        Array.Copy(speech, at, chunk, 0, chunk.Length);
                        a.Push(chunk);
                        b.Push(chunk);
                        hops += GestureStream.ProcessAll(a, b);
                    }
                    a.EndSpeech();
                    b.EndSpeech();
                    hops += GestureStream.ProcessAll(a, b);
                    t.Check(hops > 0, "hops computed together");
                    for (long f = 0; f < stream.FramesReady; ++f)
                        t.Check(a.ReadFrame(f).SequenceEqual(stream.ReadFrame(f)) && b.ReadFrame(f).SequenceEqual(stream.ReadFrame(f)),
                                "frame " + f + " computed together as alone");
                    t.Throws<C2g2Exception>(() => GestureStream.ProcessAll(a, a), "a stream listed twice");
                }
                stream.Reset();
                t.Equal(0L, stream.FramesReady, "after Reset");
                stream.StartFrom(pose);
                stream.InsertKeyframe(1.0, pose);
                stream.Push(new short[1600]);
            }
        }

        static void LiveStreamWorker()
        {
            using (var model = Model.Load(modelDir))
            {
                var stream = new GestureStream(model, new StreamOptions { Steps = 2, Seed = 3, WorkerThread = true });
                int mainThread = Thread.CurrentThread.ManagedThreadId, callbackThread = mainThread;
                long lastReady = 0;
                stream.SetReadyCallback(frames =>
                {
                    callbackThread = Thread.CurrentThread.ManagedThreadId;
                    Interlocked.Exchange(ref lastReady, frames);
                });
                t.Throws<C2g2Exception>(() => stream.Process(), "Process on a stream with a worker");
                stream.Push(MakeSpeech(2.0));
                stream.EndSpeech();
                var clock = Stopwatch.StartNew();
                while (!stream.Finished && clock.Elapsed.TotalSeconds < 120) Thread.Sleep(10);
                t.Check(stream.Finished, "the worker finished the speech");
                t.Equal(stream.FramesReady, Interlocked.Read(ref lastReady), "the callback saw the last hop");
                t.Check(callbackThread != mainThread, "the callback ran on the worker thread");
                // Disposed while the worker may still run: the callback's user data stays valid until the stream is gone.
                stream.Reset();
                stream.Push(MakeSpeech(1.0));
                stream.Dispose();
                // Left to the finaliser: it stops the worker, then frees the callback's user data.
                StartAbandonedStream(model);
                GC.Collect();
                GC.WaitForPendingFinalizers();
                GC.Collect();
                GC.WaitForPendingFinalizers();
            }
        }

        static void LiveStreamRealLength()
        {
            using (var model = Model.Load(modelDir))
            using (var mannequin = Character.Mannequin(false))
            using (var stream = new GestureStream(model, new StreamOptions { Steps = 2, Seed = 3, HopFrames = 4 }))
            {
                float[] reference = mannequin.SpeakerReference(model);
                float[] speech = MakeSpeech(2.0);
                var e = t.Throws<C2g2Exception>(() => stream.ReadFrameReal(0), "a real-length read without a reference");
                if (e != null) t.Equal(Status.InvalidArgument, e.Status, "status");
                t.Throws<C2g2Exception>(() => stream.SetReference(new float[5]), "a reference of 5 floats");
                var nan = (float[])reference.Clone();
                nan[4] = float.NaN;
                t.Throws<C2g2Exception>(() => stream.SetReference(nan), "a reference with a NaN");
                stream.SetReference(reference);
                stream.Push(speech);
                stream.EndSpeech();
                while (!stream.Finished) stream.Process();
                var frames = new List<float[]>();
                for (long f = 0; f < stream.FramesReady; ++f) frames.Add(stream.ReadFrameReal(f));
                t.Equal(30, frames.Count, "a real-length frame per frame of the speech");
                for (int b = 0; b < reference.Length / 3; ++b)
                {
                    double wanted = Length(reference, b), got = Length(frames[10], b);
                    t.Check(got <= wanted * 1.25 + 1e-6 && got >= wanted / 1.25 - 1e-6,
                            "bone " + b + " of frame 10 is " + got + " long, the reference's " + wanted);
                }
                var between = stream.ReadTimeReal(0.5);
                for (int k = 0; k < between.Length; ++k)
                    t.Check(Math.Abs(between[k] - 0.5f * (frames[7][k] + frames[8][k])) < 1e-5, "between frames 7 and 8");
                var pose = new float[stream.PoseDim];
                t.Check(!stream.TryReadTimeReal(100.0, pose), "TryReadTimeReal of a pose not computed yet");
                t.Throws<NotReadyException>(() => stream.ReadFrameReal(30), "a real-length frame not computed yet");
                t.Throws<C2g2Exception>(() => stream.SetReference(reference), "a reference after the first hop");

                // The same speaker from a real-length motion and from its file.
                using (var speaker = Motion.Create("ted_expressive", reference, 1, Representation.RealLength))
                {
                    string path = Path.Combine(work, "stream_speaker.json");
                    speaker.Write(path);
                    foreach (var give in new Action[] { () => stream.SetReference(speaker), () => stream.SetReferenceFile(path) })
                    {
                        stream.Reset();
                        give();
                        stream.Push(speech);
                        stream.EndSpeech();
                        while (!stream.Finished) stream.Process();
                        t.Check(Enumerable.SequenceEqual(frames[29], stream.ReadFrameReal(29)), "the same real-length frames");
                    }
                }
                stream.Reset();
                stream.SetReference((float[])null);
                stream.Push(speech);
                stream.Process();
                t.Throws<C2g2Exception>(() => stream.ReadTimeReal(0.0), "a real-length read once the reference is removed");
            }
        }

        static double Length(float[] vectors, int bone)
        {
            double x = vectors[3 * bone], y = vectors[3 * bone + 1], z = vectors[3 * bone + 2];
            return Math.Sqrt(x * x + y * y + z * z);
        }

        [MethodImpl(MethodImplOptions.NoInlining)]
        static void StartAbandonedStream(Model model)
        {
            var abandoned = new GestureStream(model, new StreamOptions { Steps = 2, WorkerThread = true });
            abandoned.SetReadyCallback(frames => { });
            abandoned.Push(MakeSpeech(1.0));
        }

        static void CharactersAndExport()
        {
            using (var mannequin = Character.Mannequin())
            using (var motion = SwayingMotion(20))
            {
                var names = mannequin.JointNames();
                t.Check(names.Contains("hips") && names.Contains("leftHand"), "VRM joint names");
                t.Equal(-1, mannequin.JointParent(mannequin.FindJoint("hips")), "the hips are the root");
                var e = t.Throws<C2g2Exception>(() => mannequin.FindJoint("tentacle"), "a missing joint");
                if (e != null) t.Check(e.Message.Contains("tentacle"), "the message names the joint: " + e.Message);
                var presets = Library.RetargetPresets();
                t.Check(presets.Contains("mixamo") && presets.Contains("vrm1"), "presets: " + string.Join(",", presets));
                using (var mixamo = RetargetMap.Preset("mixamo"))
                    t.Equal("mixamo", mixamo.Name, "preset name");
                using (var detected = RetargetMap.Detect(mannequin))
                using (var clip = mannequin.Retarget(motion, detected, "arms", 0.5))
                {
                    t.Check(detected.Name.Length > 0, "a detected map has a name");
                    t.Check(detected.DetectionConfidence > 0.5 && detected.DetectionConfidence <= 1, "detection confidence");
                    t.Check(detected.DetectionReport().TrimStart().StartsWith("{"), "the detection report is JSON");
                    using (var preset = RetargetMap.Preset("mixamo"))
                    {
                        var notDetected = t.Throws<C2g2Exception>(() => { var unused = preset.DetectionConfidence; }, "a preset's confidence");
                        if (notDetected != null) t.Equal(Status.InvalidArgument, notDetected.Status, "status");
                    }
                    t.Equal(20L, clip.FrameCount, "frames");
                    t.Check(clip.Report.Length > 0, "a report");
                    var capsules = mannequin.BodyCapsules(detected);
                    t.Equal(11, capsules.Length, "the body's capsules");
                    t.Check(capsules.All(c => c.Radius > 0.01f), "capsule radii");
                    using (var model = Model.Load(modelDir))
                        t.Equal(model.PoseDim, mannequin.SpeakerReference(model, detected).Length, "a speaker reference of the model's bones");
                    string bvh = Path.Combine(work, "hero.bvh");
                    clip.Export(bvh);
                    t.Check(File.ReadAllText(bvh).StartsWith("HIERARCHY"), "BVH export");
                    string png = Path.Combine(work, "preview.png");
                    clip.ExportPreview(png, new long[] { 0, 10 });
                    t.Equal(0x89, (int)File.ReadAllBytes(png)[0], "PNG preview");
                    e = t.Throws<C2g2Exception>(() => clip.Export(Path.Combine(work, "hero.fbx")), "an unknown export format");
                    if (e != null) t.Check(e.Message.Contains("hero.fbx"), "the message names the file: " + e.Message);
                }
                e = t.Throws<C2g2Exception>(() => mannequin.Retarget(motion, mask: "tentacles"), "an unknown mask");
                if (e != null) t.Check(e.Message.Contains("tentacles"), "the message names the mask: " + e.Message);
                e = t.Throws<C2g2Exception>(() => RetargetMap.FromJson("{\"not\": \"a map\"}", "inline map"), "a bad map");
                if (e != null) t.Check(e.Message.Contains("inline map"), "the message names the label: " + e.Message);
                using (var back = Character.FromGlb(mannequin.EncodeGlb()))
                    t.Equal(string.Join(",", names), string.Join(",", back.JointNames()), "the character's glb round-trips");
                string ted = Path.Combine(work, "ted.bvh");
                motion.ExportTedBvh(ted);
                t.Check(File.ReadAllText(ted).StartsWith("HIERARCHY"), "TED BVH export");
            }
        }

        static readonly string[] UnityHumanBodyBones =
        {
            "Hips", "LeftUpperLeg", "RightUpperLeg", "LeftLowerLeg", "RightLowerLeg", "LeftFoot", "RightFoot", "Spine", "Chest", "Neck",
            "Head", "LeftShoulder", "RightShoulder", "LeftUpperArm", "RightUpperArm", "LeftLowerArm", "RightLowerArm", "LeftHand",
            "RightHand", "LeftToes", "RightToes", "LeftEye", "RightEye", "Jaw", "LeftThumbProximal", "LeftThumbIntermediate",
            "LeftThumbDistal", "LeftIndexProximal", "LeftIndexIntermediate", "LeftIndexDistal", "LeftMiddleProximal",
            "LeftMiddleIntermediate", "LeftMiddleDistal", "LeftRingProximal", "LeftRingIntermediate", "LeftRingDistal",
            "LeftLittleProximal", "LeftLittleIntermediate", "LeftLittleDistal", "RightThumbProximal", "RightThumbIntermediate",
            "RightThumbDistal", "RightIndexProximal", "RightIndexIntermediate", "RightIndexDistal", "RightMiddleProximal",
            "RightMiddleIntermediate", "RightMiddleDistal", "RightRingProximal", "RightRingIntermediate", "RightRingDistal",
            "RightLittleProximal", "RightLittleIntermediate", "RightLittleDistal", "UpperChest",
        };

        static void HumanoidPoses()
        {
            using (var mannequin = Character.Mannequin(false))
            using (var motion = SwayingMotion(10))
            using (var clip = mannequin.Retarget(motion))
            {
                var humanoid = new HumanoidPose(mannequin);
                var mapped = humanoid.HumanBoneNames.Where(n => n != null).ToArray();
                foreach (string name in mapped) t.Check(UnityHumanBodyBones.Contains(name), name + " is a HumanBodyBones name");
                t.Equal(mapped.Length, mapped.Distinct().Count(), "each human bone driven once");
                foreach (string needed in new[] { "Hips", "Spine", "Chest", "UpperChest", "Neck", "Head", "LeftUpperArm", "RightHand",
                                                  "LeftThumbProximal", "RightLittleDistal" })
                    t.Check(mapped.Contains(needed), needed + " is driven");
                t.Equal("LeftThumbIntermediate", HumanoidPose.HumanBodyBoneName("leftThumbProximal"), "VRM's thumb names");

                var pose = clip.SamplePose(0.3);
                var world = new float[4 * clip.JointCount];
                humanoid.WorldRotations(pose, world, false);
                var parents = mannequin.JointParents();
                var expected = new float[4];
                for (int j = 0; j < parents.Length; ++j)
                {
                    if (parents[j] < 0)
                        Array.Copy(pose.Rotations, 4 * j, expected, 0, 4);
                    else
                        HumanoidPose.Multiply(world, 4 * parents[j], pose.Rotations, 4 * j, expected, 0);
                    for (int k = 0; k < 4; ++k)
                        if (Math.Abs(expected[k] - world[4 * j + k]) > 1e-6) t.Fail("joint " + j + ": world = parent world * local");
                }
                CheckUnitQuaternions(world, "world rotations");
                var leftHanded = new float[world.Length];
                humanoid.WorldRotations(pose, leftHanded, true);
                for (int j = 0; j < parents.Length; ++j)
                    t.Check(leftHanded[4 * j] == world[4 * j] && leftHanded[4 * j + 1] == -world[4 * j + 1] &&
                            leftHanded[4 * j + 2] == -world[4 * j + 2] && leftHanded[4 * j + 3] == world[4 * j + 3],
                            "joint " + j + " mirrored to left-handed axes");
                // A rotation of 90° about y and one about x compose as in any quaternion library.
                float h = (float)Math.Sqrt(0.5);
                var q = new float[4];
                HumanoidPose.Multiply(new[] { 0f, h, 0f, h }, 0, new[] { h, 0f, 0f, h }, 0, q, 0);
                t.Check(Math.Abs(q[0] - 0.5f) < 1e-6 && Math.Abs(q[1] - 0.5f) < 1e-6 && Math.Abs(q[2] + 0.5f) < 1e-6 &&
                        Math.Abs(q[3] - 0.5f) < 1e-6, "Hamilton product: " + string.Join(" ", q));
            }
        }
    }
}
