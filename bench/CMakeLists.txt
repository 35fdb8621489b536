# Benchmarks: Google Benchmark programs and scripts that time the real command.
# See bench/README.md for how to run them and what the targets are.
find_package(benchmark REQUIRED)
