"""Speed and memory benchmarks of booster-sym: ``python -m benchmarks``."""
