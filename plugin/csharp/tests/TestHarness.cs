using System;
using System.Collections.Generic;

namespace C2g2.Tests
{
    /// <summary>A minimal test runner for the Mono test programs: named cases, checks, a closing "N passed, N failed" line.</summary>
    internal sealed class TestHarness
    {
        int passed, failed;
        readonly List<string> failures = new List<string>();
        string current;
        int currentFailures;

        public void Run(string name, Action body)
        {
            current = name;
            currentFailures = 0;
            var clock = System.Diagnostics.Stopwatch.StartNew();
            try
            {
                body();
            }
            catch (Exception e)
            {
                Fail("threw " + e);
            }
            string took = " (" + clock.Elapsed.TotalSeconds.ToString("0.00", System.Globalization.CultureInfo.InvariantCulture) + " s)";
            if (currentFailures == 0)
            {
                ++passed;
                Console.WriteLine("[ PASS ] " + name + took);
            }
            else
            {
                ++failed;
                Console.WriteLine("[ FAIL ] " + name + took);
            }
        }

        public void Fail(string what)
        {
            ++currentFailures;
            string line = current + ": " + what;
            failures.Add(line);
            Console.WriteLine("  " + line);
        }

        public void Check(bool condition, string what)
        {
            if (!condition) Fail(what);
        }

        public void Equal<T>(T expected, T actual, string what)
        {
            if (!EqualityComparer<T>.Default.Equals(expected, actual))
                Fail(what + ": expected " + expected + ", got " + actual);
        }

        /// <summary>Calls body, which must throw T; returns it (null after a failure).</summary>
        public T Throws<T>(Action body, string what) where T : Exception
        {
            try
            {
                body();
            }
            catch (T e)
            {
                return e;
            }
            catch (Exception e)
            {
                Fail(what + ": threw " + e.GetType().Name + " (" + e.Message + "), not " + typeof(T).Name);
                return null;
            }
            Fail(what + ": threw nothing, expected " + typeof(T).Name);
            return null;
        }

        /// <summary>Prints the summary; the exit status: 0 when every case passed.</summary>
        public int Finish()
        {
            foreach (var line in failures) Console.WriteLine("FAILED: " + line);
            Console.WriteLine(passed + " passed, " + failed + " failed");
            return failed == 0 && passed > 0 ? 0 : 1;
        }
    }
}
