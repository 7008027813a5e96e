// What the x86-64 CPU this program runs on offers to the code that picks a vector width at run
// time (the sensing kernels, the array forms of det_math). Asked once, on first use
// (function-local statics, so no static-initialisation order issue); __builtin_cpu_supports also
// checks that the OS saves the vector registers. Elsewhere (another architecture or compiler)
// both answers are false and the portable code runs.
#pragma once

namespace medea {

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MEDEA_X86_DISPATCH 1

inline bool CpuHasAvx2() {
  static const bool has = [] {
    __builtin_cpu_init();  // required before __builtin_cpu_supports outside main's lifetime
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return has;
}

// The AVX-512 subsets the sensing kernel uses (F, VL, BW, DQ), with BMI2 and POPCNT.
inline bool CpuHasAvx512Kernels() {
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
           __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt");
  }();
  return has;
}

#else

inline bool CpuHasAvx2() { return false; }
inline bool CpuHasAvx512Kernels() { return false; }

#endif

}  // namespace medea
