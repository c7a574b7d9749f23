#pragma once
// CRPLAN_HOT_LOOP marks a function whose loops vectorise: GCC compiles it twice, for AVX2 and for
// baseline x86-64, and picks one when the library is loaded (function multi-versioning), so the
// library stays portable and uses the wider vectors where the CPU has them. AVX2 alone brings no
// fused multiply-add, so both versions give the same results. Clang 14 (the fuzz build) refuses
// target_clones on a member function declared without it, so it compiles the baseline version only.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CRPLAN_HOT_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define CRPLAN_HOT_LOOP
#endif
