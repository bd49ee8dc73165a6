// One clone of a function per instruction set (AVX-512, AVX2, baseline x86-64), chosen when
// the program loads (GCC's function multi-versioning). A file that uses it is compiled with
// -ffp-contract=off (src/core/CMakeLists.txt): without fused multiply-adds, and as GCC does
// not reassociate floating-point sums, every clone rounds exactly as the baseline does, so
// results are the same bits on any machine.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define BUOYSIM_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#define BUOYSIM_INDEPENDENT_ITERATIONS _Pragma("GCC ivdep")
#else
#define BUOYSIM_CLONES
#define BUOYSIM_INDEPENDENT_ITERATIONS
#endif
