# Google Benchmark suites; scripts/bench runs them and writes results/bench.json.
