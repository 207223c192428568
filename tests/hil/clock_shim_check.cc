// Run inside tools/vcan-sandbox: the clocks a guest process reads agree with the guest kernel's.
// In User-Mode Linux, tools/uml/clock_shim.c answers clock_gettime from the TSC; this checks
// that it is the one answering, and that for 1.5 s (renewing its anchors 15 times)
// CLOCK_MONOTONIC agrees with the kernel's clock (a read of which takes ~60 us there) and never
// goes backwards, and CLOCK_REALTIME is the same clock, in two threads at once. Natively (no
// shim) the same checks hold against the vDSO.
#include <dlfcn.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string_view>
#include <thread>
#include <vector>

namespace {

std::int64_t Ns(const timespec& t) { return std::int64_t{t.tv_sec} * 1'000'000'000 + t.tv_nsec; }

std::int64_t LibcNs(clockid_t id) {
  timespec t{};
  clock_gettime(id, &t);
  return Ns(t);
}

std::int64_t KernelNs(clockid_t id) {
  timespec t{};
  syscall(SYS_clock_gettime, id, &t);
  return Ns(t);
}

struct Result {
  std::int64_t median_gap_ns = 0;  // |libc - kernel|, kernel read between two libc reads
  std::int64_t worst_gap_ns = 0;
  int backwards = 0;
};

// How far the kernel's reading lies outside the two libc readings around it.
Result Compare(clockid_t id) {
  Result r;
  std::vector<std::int64_t> gaps;
  std::int64_t last = LibcNs(id);
  const std::int64_t end = last + 1'500'000'000;
  while (last < end) {
    const std::int64_t before = LibcNs(id);
    const std::int64_t kernel = KernelNs(id);
    const std::int64_t after = LibcNs(id);
    if (before < last || after < before) ++r.backwards;
    std::int64_t gap = 0;
    if (kernel < before) gap = before - kernel;
    if (kernel > after) gap = kernel - after;
    gaps.push_back(gap);
    last = after;
    for (int i = 0; i < 2000; ++i) LibcNs(id);  // reads between kernel calls, as a DDS process
  }
  std::sort(gaps.begin(), gaps.end());
  if (!gaps.empty()) {
    r.median_gap_ns = gaps[gaps.size() / 2];
    r.worst_gap_ns = gaps.back();
  }
  return r;
}

}  // namespace

int main() {
  Dl_info info{};
  const bool shimmed =
      dladdr(reinterpret_cast<void*>(&clock_gettime), &info) != 0 && info.dli_fname != nullptr &&
      std::string_view(info.dli_fname).find("clock_shim") != std::string_view::npos;
  const bool want_shim = std::getenv("ACTIVEDOOR_UML_TSC_HZ") != nullptr;
  std::printf("clock_gettime comes from %s\n", info.dli_fname ? info.dli_fname : "?");

  Result mono, real;
  std::thread other([&] { real = Compare(CLOCK_REALTIME); });
  mono = Compare(CLOCK_MONOTONIC);
  other.join();

  int failures = 0;
  auto check = [&](bool ok, const char* what, long long value) {
    std::printf("%s: %s (%lld)\n", ok ? "ok" : "FAIL", what, value);
    if (!ok) ++failures;
  };
  check(shimmed == want_shim, "the clock shim answers exactly when the sandbox set its TSC rate",
        want_shim);
  // A wrong TSC rate shows in most readings: 1 % of the 50 ms that a reading lies after its
  // anchor on average is 500 us, so the median must stay within 250 us. A loaded guest's kernel
  // steps its own clock when it has fallen behind, which the shim follows at its next anchor
  // (100 ms later): that shows in single readings only, bounded by the step, so the worst one
  // is allowed 20 ms.
  constexpr std::int64_t kTolerance = 250'000;
  constexpr std::int64_t kStepTolerance = 20'000'000;
  check(mono.median_gap_ns <= kTolerance,
        "CLOCK_MONOTONIC within 250 us of the kernel's at the median, ns", mono.median_gap_ns);
  check(mono.worst_gap_ns <= kStepTolerance,
        "CLOCK_MONOTONIC within 20 ms of the kernel's at worst, ns", mono.worst_gap_ns);
  // The guest kernel steps its wall clock to the host's when a loaded guest has fallen behind,
  // and the shim follows at its next anchor; nothing of the product times itself by the wall
  // clock (the runtime's clock is CLOCK_MONOTONIC). So CLOCK_REALTIME only has to be the same
  // clock: within 1 s.
  constexpr std::int64_t kWallTolerance = 1'000'000'000;
  check(real.worst_gap_ns <= kWallTolerance, "CLOCK_REALTIME within 1 s of the kernel's, worst ns",
        real.worst_gap_ns);
  check(mono.backwards == 0, "CLOCK_MONOTONIC never went backwards, times", mono.backwards);
  return failures == 0 ? 0 : 1;
}
