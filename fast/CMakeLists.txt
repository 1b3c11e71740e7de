# fast/: the optimised SIMD rasterizer
