#pragma once
/// @file
/// The vector registers of the ISA level this translation unit is compiled
/// for, as the narrow-product kernel (small_matmul.cc) sizes its tiles by
/// them. The level is the build's ATC_ISA (top-level CMakeLists.txt), which
/// sets -march; the compiler's macros are what that -march enables.
///
/// | ATC_ISA              | registers | floats per register | fused multiply-add |
/// |----------------------|-----------|---------------------|--------------------|
/// | x86-64-v4 (AVX-512)  | 32 zmm    | 16                  | yes                |
/// | x86-64-v3 (AVX2+FMA) | 16 ymm    | 8                   | yes                |
/// | x86-64-v2, baseline  | 16 xmm    | 4                   | no (SSE2, safe on every x86-64) |

namespace atc::nn::isa {

#if defined(__AVX512F__)
inline constexpr int kVectorRegisters = 32;
inline constexpr int kFloatsPerVector = 16;
#elif defined(__AVX2__) && defined(__FMA__)
inline constexpr int kVectorRegisters = 16;
inline constexpr int kFloatsPerVector = 8;
#else
inline constexpr int kVectorRegisters = 16;
inline constexpr int kFloatsPerVector = 4;
#endif

#if defined(__FMA__)
inline constexpr bool kFusedMultiplyAdd = true;
#else
inline constexpr bool kFusedMultiplyAdd = false;
#endif

/// The level these constants describe, as the build names it (ATC_ISA).
inline constexpr const char* kLevel = ATC_ISA_LEVEL;

constexpr bool level_is(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) ++a, ++b;
  return *a == *b;
}
// A translation unit compiled with other -march flags than its level would
// size its tiles for the wrong register file.
static_assert(!level_is(kLevel, "x86-64-v4") || kFloatsPerVector == 16, "ATC_ISA x86-64-v4 without AVX-512F");
static_assert(!level_is(kLevel, "x86-64-v3") || (kFloatsPerVector == 8 && kFusedMultiplyAdd),
              "ATC_ISA x86-64-v3 without AVX2 and FMA");

}  // namespace atc::nn::isa
