#pragma once
// What the fuzz targets share: a property check that reports and aborts (libFuzzer keeps the
// input that aborted), the entry-point macro, and the firmware codes' rounding rule. Each
// target's body is an ordinary function so the gtest suite (built with g++) can replay the corpus
// through it without libFuzzer.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#define RG_FUZZ_CHECK(cond, what)                                                               \
  do {                                                                                          \
    if (!(cond)) {                                                                              \
      std::fprintf(stderr, "%s:%d: fuzz property failed: %s (%s)\n", __FILE__, __LINE__, #cond, \
                   what);                                                                       \
      std::abort();                                                                             \
    }                                                                                           \
  } while (0)

// In the libFuzzer build (RG_FUZZ_ENTRY) each target file also defines the libFuzzer entry.
#ifdef RG_FUZZ_ENTRY
#define RG_FUZZ_TARGET(fn)                                                            \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    return fn(data, size);                                                            \
  }
#else
#define RG_FUZZ_TARGET(fn)
#endif

namespace rg::fuzz {

// One input through each target; 0 always (a violated property aborts).
int scenario_one_input(const std::uint8_t* data, std::size_t size);
int mit_motor_one_input(const std::uint8_t* data, std::size_t size);
int gripper_one_input(const std::uint8_t* data, std::size_t size);
int udp_framing_one_input(const std::uint8_t* data, std::size_t size);

// A code the firmware packed again in float: the same, or one below (its float rounding).
inline bool same_or_one_below(int want, int got) { return got == want || got == want - 1; }

}  // namespace rg::fuzz
