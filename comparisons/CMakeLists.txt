# comparisons/: the shadeproof command line and harness
