/*
 * clock_shim: LD_PRELOAD for the processes inside the User-Mode Linux guest of tools/vcan-sandbox.
 * It reads CLOCK_MONOTONIC and CLOCK_REALTIME from the CPU's time-stamp counter instead of
 * asking the guest kernel each time.
 *
 * Why: UML has no vDSO, so clock_gettime is a real system call there. Every system call of a
 * guest process stops it, goes through ptrace to UML's kernel thread and back: about 60 us on
 * this machine kind, against 20 ns natively. A DDS process reads the clock about ten times per
 * sample, so at 100 Hz the door's three processes (world, hal ECU, control ECU) spent more than
 * the guest's one CPU on reading the time. The door then fell into its safe state, because
 * sensor frames were late by 100 ms and more. With this shim the same run needs about a fifth
 * of the CPU.
 *
 * How: the guest's clocks run at the host's CLOCK_MONOTONIC rate (UML's clock source is the
 * host's clock_gettime), and the host's TSC is invariant (tsc_rate checks this). vcan-sandbox
 * measures the TSC rate on the host, where the clock is cheap to read, and passes it in
 * ACTIVEDOOR_UML_TSC_HZ. The shim then keeps one anchor (tsc, ns) per clock, taken with a real
 * system call and renewed every 100 ms. A read is ns = anchor.ns + (rdtsc - anchor.tsc) / rate.
 * Renewing the anchor bounds the drift: at the 500 ppm an NTP slew may reach, it is 50 us. Reads
 * never go backwards: a process-wide high-water mark absorbs the small step a renewal may make.
 * (Nothing sets the guest's clocks, so it never holds CLOCK_REALTIME back after a real step.)
 *
 * Every other clock (CLOCK_BOOTTIME, CPU-time clocks, ...) and every process without a valid
 * ACTIVEDOOR_UML_TSC_HZ goes to the kernel unchanged. gettimeofday and time use CLOCK_REALTIME.
 */
#define _GNU_SOURCE
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/syscall.h>
#include <sys/time.h>
#include <time.h>
#include <unistd.h>
#include <x86intrin.h>

#define RENEW_NS 100000000 /* anchor age limit: 100 ms */
#define MAX_CALL_NS 200000 /* a renewal's system call takes ~60 us; longer: it was preempted */

/* A seqlock: seq is odd while the anchor is written. */
struct anchor {
  _Atomic unsigned seq;
  uint64_t tsc;
  int64_t ns;
};

/* Two anchors per clock: a renewal writes the one readers are not using, then publishes it, so a
 * reader retries only if it was descheduled across two renewals. */
struct tsc_clock {
  clockid_t id;
  struct anchor slot[2];
  _Atomic int current;  /* -1: no anchor yet */
  _Atomic int renewing; /* one renewal at a time; others read the old anchor meanwhile */
  _Atomic int64_t high_water;
};

static double ns_per_tick; /* 0: the shim is off */
static uint64_t renew_ticks;
static uint64_t max_call_ticks;
static struct tsc_clock monotonic = {.id = CLOCK_MONOTONIC, .current = -1};
static struct tsc_clock realtime = {.id = CLOCK_REALTIME, .current = -1};

static int64_t kernel_ns(clockid_t id) {
  struct timespec t;
  syscall(SYS_clock_gettime, id, &t);
  return (int64_t)t.tv_sec * 1000000000 + t.tv_nsec;
}

/* A fork may happen while another thread renews; the child has only the forking thread. */
static void reset_in_child(void) {
  atomic_store(&monotonic.renewing, 0);
  atomic_store(&realtime.renewing, 0);
}

__attribute__((constructor)) static void init(void) {
  const char* text = getenv("ACTIVEDOOR_UML_TSC_HZ");
  if (text == NULL) return;
  char* end;
  double hz = strtod(text, &end);
  if (*end != '\0' || !(hz >= 1e7 && hz <= 1e11)) return;
  ns_per_tick = 1e9 / hz;
  renew_ticks = (uint64_t)(hz * (RENEW_NS / 1e9));
  max_call_ticks = (uint64_t)(hz * (MAX_CALL_NS / 1e9));
  pthread_atfork(NULL, NULL, reset_in_child);
}

/* Takes a new anchor; false if another thread is at it, or the call was too slow to trust. */
static int renew(struct tsc_clock* c) {
  int expected = 0;
  if (!atomic_compare_exchange_strong(&c->renewing, &expected, 1)) return 0;
  uint64_t before = __rdtsc();
  int64_t ns = kernel_ns(c->id);
  uint64_t after = __rdtsc();
  /* Descheduled during the call: when the kernel read its clock is too uncertain. The old
   * anchor serves until the next read tries again. */
  if (after - before > max_call_ticks && atomic_load(&c->current) >= 0) {
    atomic_store(&c->renewing, 0);
    return 0;
  }
  struct anchor* a = &c->slot[atomic_load(&c->current) == 0 ? 1 : 0];
  atomic_fetch_add(&a->seq, 1);
  a->tsc = before + (after - before) / 2; /* the kernel read the clock in between */
  a->ns = ns;
  atomic_fetch_add(&a->seq, 1);
  atomic_store(&c->current, (int)(a - c->slot));
  atomic_store(&c->renewing, 0);
  return 1;
}

static int64_t tsc_ns(struct tsc_clock* c) {
  for (;;) {
    int i = atomic_load(&c->current);
    if (i < 0) {
      renew(c);
      if (atomic_load(&c->current) < 0) return kernel_ns(c->id); /* another thread renews */
      continue;
    }
    unsigned seq = atomic_load(&c->slot[i].seq);
    uint64_t tsc = c->slot[i].tsc;
    int64_t anchor_ns = c->slot[i].ns;
    atomic_thread_fence(memory_order_acquire);
    if ((seq & 1) || atomic_load(&c->slot[i].seq) != seq) continue; /* being rewritten */
    uint64_t ticks = __rdtsc() - tsc;
    if (ticks > renew_ticks && atomic_load(&c->renewing) == 0 && renew(c)) continue;
    int64_t ns = anchor_ns + (int64_t)((double)ticks * ns_per_tick);
    int64_t high = atomic_load(&c->high_water);
    while (ns > high && !atomic_compare_exchange_weak(&c->high_water, &high, ns)) {
    }
    return ns > high ? ns : high;
  }
}

int clock_gettime(clockid_t id, struct timespec* ts) {
  struct tsc_clock* c = NULL;
  if (ns_per_tick > 0) {
    if (id == CLOCK_MONOTONIC || id == CLOCK_MONOTONIC_COARSE) c = &monotonic;
    if (id == CLOCK_REALTIME || id == CLOCK_REALTIME_COARSE) c = &realtime;
  }
  if (c == NULL) return (int)syscall(SYS_clock_gettime, id, ts);
  int64_t ns = tsc_ns(c);
  ts->tv_sec = ns / 1000000000;
  ts->tv_nsec = ns % 1000000000;
  return 0;
}

int gettimeofday(struct timeval* restrict tv, void* restrict tz) {
  (void)tz; /* obsolete; glibc fills nothing into it either */
  struct timespec t;
  clock_gettime(CLOCK_REALTIME, &t);
  tv->tv_sec = t.tv_sec;
  tv->tv_usec = t.tv_nsec / 1000;
  return 0;
}

time_t time(time_t* out) {
  struct timespec t;
  clock_gettime(CLOCK_REALTIME, &t);
  if (out != NULL) *out = t.tv_sec;
  return t.tv_sec;
}
