# Benchmarks (Google Benchmark): build/bin/locogen_bench. See bench/README.md.
