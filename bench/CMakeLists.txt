# Benchmarks: added by the modules that have them.
