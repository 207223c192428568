// Residual error rate of the E2E profiles: how many corrupted frames still pass the profile's
// CRC check. For each profile (P01: CRC-8 SAE J1850; P05: CRC-16/CCITT-FALSE) and each frame
// size of the door bus, a protected frame with random data is mutated N times per class:
//   k-bit   k distinct random bits flipped, k = 1..8
//   burst   a burst of 3..16 bits (first and last flipped, the ones between at random)
//   random  the whole frame replaced by random bytes
// and the frames whose CRC still matches are counted (the counter is not looked at: a mutation
// that also happens to leave an acceptable counter would be used as data). Where none pass, the
// rate is below 3/N with 95 % confidence (rule of three). Fixed seed: the same table every run.
//
//   e2e_residual_bench [--samples N]     (default 1000000 per class, profile and size)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/frame.h"

namespace {

using namespace activedoor::can;

constexpr std::uint16_t kDataId = 0x0D21;

bool Passes(E2eProfile profile, const Frame& frame) {
  const std::span<const std::uint8_t> bytes(frame.data.data(), frame.size);
  if (profile == E2eProfile::kP01 && E2eCounter(bytes) >= kE2eCounterModulo) return false;
  return E2eReadCrc(profile, bytes) == E2eComputeCrc(profile, kDataId, bytes);
}

void Flip(Frame& frame, int bit) {
  frame.data[static_cast<std::size_t>(bit / 8)] ^= static_cast<std::uint8_t>(0x80 >> (bit % 8));
}

std::string Rate(std::uint64_t passed, std::uint64_t samples) {
  char text[48];
  if (passed == 0) {
    std::snprintf(text, sizeof text, "0 (< %.1e)", 3.0 / static_cast<double>(samples));
  } else {
    std::snprintf(text, sizeof text, "%.2e",
                  static_cast<double>(passed) / static_cast<double>(samples));
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t samples = 1'000'000;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--samples") == 0 && i + 1 < argc) {
      samples = std::strtoull(argv[++i], nullptr, 10);
    } else {
      std::fprintf(stderr, "usage: e2e_residual_bench [--samples N]\n");
      return 2;
    }
  }
  if (samples == 0) return 2;
  std::mt19937_64 rng(20261221);
  const std::uint8_t sizes[] = {8, 12, 16};
  const E2eProfile profiles[] = {E2eProfile::kP01, E2eProfile::kP05};
  std::printf(
      "Residual error rate (corrupted frames whose CRC still matches), %llu samples per "
      "cell\n\n",
      static_cast<unsigned long long>(samples));
  std::printf("| profile | bytes |");
  for (int k = 1; k <= 8; ++k) std::printf(" %d-bit |", k);
  std::printf(" burst 3..16 | random |\n|---|---:|");
  for (int k = 0; k < 10; ++k) std::printf("---:|");
  std::printf("\n");
  for (E2eProfile profile : profiles) {
    for (std::uint8_t size : sizes) {
      Frame clean;
      clean.fd = true;
      clean.size = size;
      for (std::uint8_t i = 0; i < size; ++i) clean.data[i] = static_cast<std::uint8_t>(rng());
      E2eProtector protector(profile, kDataId, 7);
      if (!protector.Protect(clean)) return 1;
      const int bits = 8 * size;
      std::printf("| %s | %u |", ToString(profile), size);
      for (int k = 1; k <= 8; ++k) {
        std::uint64_t passed = 0;
        for (std::uint64_t n = 0; n < samples; ++n) {
          Frame f = clean;
          int chosen[8];
          for (int j = 0; j < k; ++j) {
            bool fresh;
            do {
              chosen[j] = static_cast<int>(rng() % static_cast<std::uint64_t>(bits));
              fresh = true;
              for (int m = 0; m < j; ++m) fresh = fresh && chosen[m] != chosen[j];
            } while (!fresh);
            Flip(f, chosen[j]);
          }
          passed += Passes(profile, f) ? 1 : 0;
        }
        std::printf(" %s |", Rate(passed, samples).c_str());
      }
      std::uint64_t passed = 0;
      for (std::uint64_t n = 0; n < samples; ++n) {
        Frame f = clean;
        const int length = 3 + static_cast<int>(rng() % 14);
        const int start = static_cast<int>(rng() % static_cast<std::uint64_t>(bits - length + 1));
        Flip(f, start);
        Flip(f, start + length - 1);
        for (int b = 1; b < length - 1; ++b) {
          if (rng() & 1) Flip(f, start + b);
        }
        passed += Passes(profile, f) ? 1 : 0;
      }
      std::printf(" %s |", Rate(passed, samples).c_str());
      passed = 0;
      for (std::uint64_t n = 0; n < samples; ++n) {
        Frame f = clean;
        for (std::uint8_t i = 0; i < size; ++i) f.data[i] = static_cast<std::uint8_t>(rng());
        if (std::memcmp(f.data.data(), clean.data.data(), size) == 0) continue;
        passed += Passes(profile, f) ? 1 : 0;
      }
      std::printf(" %s |\n", Rate(passed, samples).c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
