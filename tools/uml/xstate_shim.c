/*
 * xstate_shim: LD_PRELOAD for User-Mode Linux (Debian's /usr/bin/linux.uml, 6.1) on hosts whose
 * XSAVE state differs in size from the buffer UML was built with. tools/vcan-sandbox loads it
 * into the UML process only.
 *
 * Why: UML runs each guest address space as a host process and switches guest threads in and
 * out of it with ptrace. It saves a thread's FPU/vector state with
 * ptrace(PTRACE_GETREGSET, pid, NT_X86_XSTATE, {buf, N}) and restores it with PTRACE_SETREGSET,
 * N fixed at build time (2696 bytes in this binary: the standard XSAVE layout up to PKRU, i.e.
 * x87, SSE, AVX, MPX, AVX-512, PKRU). The host kernel fails SETREGSET with EFAULT unless N is
 * exactly its own XSAVE size (11008 bytes with AMX), and UML panics on the first return to guest
 * user space ("ptrace set fp regs failed, errno = 14"). GETREGSET merely truncates to N.
 *
 * What: SETREGSET of NT_X86_XSTATE with a size other than the host's goes out with the host's
 * size: UML's bytes as far as both layouts go, components beyond them marked as in their initial
 * state (their XSTATE_BV bits cleared). Every other ptrace call goes to libc's ptrace unchanged.
 *
 * Why that loses nothing: the components beyond UML's buffer are dropped only if they are AMX
 * tile state (XTILECFG, XTILEDATA), which a process may use only after it asked the host kernel
 * for permission (arch_prctl ARCH_REQ_XCOMP_PERM). UML never does, and a guest's arch_prctl goes
 * to the guest kernel, not the host: the tile state of UML's host processes is always initial.
 * If the host has any other component beyond UML's buffer (an UML built with a smaller buffer
 * on an AVX-512 host, a future extension), the shim says so on stderr and changes nothing:
 * UML then fails as it would without it, instead of silently losing guest register state.
 * No locking: all ptrace calls come from UML's one kernel thread (only the tracer may ptrace).
 */
#define _GNU_SOURCE
#include <cpuid.h>
#include <dlfcn.h>
#include <errno.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ptrace.h>
#include <sys/types.h>
#include <sys/uio.h>

#define NT_X86_XSTATE_ 0x202 /* <linux/elf.h>, which clashes with <elf.h> */
#define SW_XCR0_OFF 464      /* the kernel reports XCR0 here (i387 sw_reserved) */
#define XSTATE_BV_OFF 512    /* XSAVE header: XSTATE_BV, its first u64 */
#define PROBE_SIZE 65536     /* > any XSAVE size; the kernel shrinks iov_len to the real one */
#define AMX_MASK ((1ull << 17) | (1ull << 18)) /* XTILECFG, XTILEDATA */

typedef long (*ptrace_fn)(enum __ptrace_request, ...);

static ptrace_fn real_ptrace;
static enum { UNKNOWN, PASS, PAD } mode = UNKNOWN;
static size_t uml_size;      /* UML's buffer (the same in every call) */
static size_t host_size;     /* the host's XSAVE size */
static size_t copy_size;     /* min(uml_size, host_size) */
static uint64_t keep_mask;   /* XSTATE_BV bits of the components within copy_size */
static unsigned char* whole; /* host_size bytes sent to the kernel */

/* Decides, from the first NT_X86_XSTATE call (pid: a stopped tracee), whether and how to pad. */
static void setup(pid_t pid, size_t len) {
  unsigned char* probe = calloc(1, PROBE_SIZE);
  struct iovec iov = {probe, PROBE_SIZE};
  uint64_t xcr0, drop = 0;
  int saved_errno = errno;
  if (probe == NULL || real_ptrace(PTRACE_GETREGSET, pid, (void*)NT_X86_XSTATE_, &iov) != 0)
    goto out; /* undecided: again at the next call */
  mode = PASS;
  if (iov.iov_len == len || iov.iov_len <= XSTATE_BV_OFF + 64) goto out;
  uml_size = len;
  host_size = iov.iov_len;
  copy_size = len < host_size ? len : host_size;
  memcpy(&xcr0, probe + SW_XCR0_OFF, sizeof xcr0);
  keep_mask = xcr0 & 3; /* x87, SSE: in the legacy area */
  for (int i = 2; i < 63; i++) {
    unsigned size, offset, ecx, edx;
    if (!(xcr0 & (1ull << i))) continue;
    __cpuid_count(0xd, i, size, offset, ecx, edx); /* standard-format size and offset */
    if (offset + size <= copy_size)
      keep_mask |= 1ull << i;
    else
      drop |= 1ull << i;
  }
  if (drop & ~AMX_MASK) {
    fprintf(stderr,
            "xstate_shim: the host's XSAVE components %#llx lie beyond UML's %zu bytes "
            "and are not AMX: not padding\n",
            (unsigned long long)(drop & ~AMX_MASK), len);
    goto out;
  }
  if ((whole = calloc(1, host_size)) != NULL) mode = PAD;
out:
  free(probe);
  errno = saved_errno;
}

long ptrace(enum __ptrace_request req, ...) {
  va_list ap;
  va_start(ap, req);
  pid_t pid = va_arg(ap, pid_t);
  void* addr = va_arg(ap, void*);
  void* data = va_arg(ap, void*);
  va_end(ap);
  if (real_ptrace == NULL && (real_ptrace = (ptrace_fn)dlsym(RTLD_NEXT, "ptrace")) == NULL) {
    errno = ENOSYS;
    return -1;
  }
  if (req == PTRACE_SETREGSET && addr == (void*)NT_X86_XSTATE_) {
    struct iovec* iov = data;
    if (mode == UNKNOWN) setup(pid, iov->iov_len);
    if (mode == PAD && iov->iov_len == uml_size) {
      uint64_t bv;
      memcpy(whole, iov->iov_base, copy_size);
      memcpy(&bv, whole + XSTATE_BV_OFF, sizeof bv);
      bv &= keep_mask;
      memcpy(whole + XSTATE_BV_OFF, &bv, sizeof bv);
      struct iovec padded = {whole, host_size};
      return real_ptrace(PTRACE_SETREGSET, pid, addr, &padded);
    }
  }
  return real_ptrace(req, pid, addr, data);
}
