# benchmarks (Google Benchmark)
