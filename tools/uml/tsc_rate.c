/*
 * tsc_rate: prints the rate of this machine's time-stamp counter in ticks per second of
 * CLOCK_MONOTONIC, for clock_shim.c (tools/vcan-sandbox runs it on the host, where reading the
 * clock is cheap). Exits 1, printing nothing, if the TSC is not invariant (CPUID 0x80000007
 * EDX bit 8): then its rate may change with the CPU's frequency or stop in sleep states.
 *
 * It reads TSC and clock together several times at the start and after 50 ms, and keeps the
 * tightest bracket of each: a pair read across an interrupt would skew the rate.
 */
#include <cpuid.h>
#include <stdint.h>
#include <stdio.h>
#include <time.h>
#include <x86intrin.h>

struct sample {
  uint64_t tsc; /* mid-point of the bracket */
  int64_t ns;
};

static struct sample tightest(void) {
  struct sample best = {0, 0};
  uint64_t best_width = UINT64_MAX;
  for (int i = 0; i < 100; i++) {
    struct timespec t;
    uint64_t before = __rdtsc();
    clock_gettime(CLOCK_MONOTONIC, &t);
    uint64_t after = __rdtsc();
    if (after - before < best_width) {
      best_width = after - before;
      best.tsc = before + (after - before) / 2;
      best.ns = (int64_t)t.tv_sec * 1000000000 + t.tv_nsec;
    }
  }
  return best;
}

int main(void) {
  unsigned eax, ebx, ecx, edx;
  if (!__get_cpuid(0x80000007, &eax, &ebx, &ecx, &edx) || !(edx & (1u << 8))) return 1;
  struct sample start = tightest();
  struct timespec pause = {0, 50000000};
  nanosleep(&pause, NULL);
  struct sample end = tightest();
  printf("%.0f\n", (double)(end.tsc - start.tsc) * 1e9 / (double)(end.ns - start.ns));
  return 0;
}
