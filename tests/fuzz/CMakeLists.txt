# Fuzz targets (libFuzzer, clang): wired by this file.
