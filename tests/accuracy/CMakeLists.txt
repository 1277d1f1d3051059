# Accuracy tests: see tests/accuracy/*.cpp (wired by this file).
