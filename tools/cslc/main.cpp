// cslc: check, convert and draw CSL files. All the work is in driver/cslc; this file
// tunes the heap and owns the flag `cslc watch` stops on.
#include <atomic>
#include <csignal>
#include <iostream>

#include "driver/command_line.h"
#include "driver/cslc/cslc.h"

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace {

// A run of cslc is short and allocation-heavy (reading a large controller builds a few
// hundred thousand small objects), and on a VM a page fault costs more than the work
// done in the page. So the heap grows in large steps, keeps what it gets, serves large
// blocks too (no separate mmap each), and asks for transparent huge pages: about 30x
// fewer faults on a 10,000-mission file. Process-wide policy: the cslc main only; the
// libraries never touch the allocator. If the kernel has no THP, nothing changes.
void tune_heap() {
  constexpr int kStep = 64 << 20;
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's maximum
  mallopt(M_TOP_PAD, kStep);
  mallopt(M_TRIM_THRESHOLD, 2 * kStep);
  auto* begin = static_cast<char*>(sbrk(0));
  void* volatile grow = std::malloc(16 << 20);  // more than the heap has: it grows by the pad
  std::free(grow);
  auto* end = static_cast<char*>(sbrk(0));
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  auto first = (reinterpret_cast<std::uintptr_t>(begin) + kHuge - 1) & ~(kHuge - 1);
  auto last = reinterpret_cast<std::uintptr_t>(end);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

}  // namespace
#else
namespace {
void tune_heap() {}
}  // namespace
#endif

namespace {
// The one process-wide flag a signal handler may set; `cslc watch` ends on it (exit 0).
// The handler is installed only by watch (arm), so Ctrl-C stops any other run at once.
std::atomic<bool> g_stop{false};
extern "C" void request_stop(int /*signal*/) { g_stop.store(true); }
}  // namespace

int main(int argc, char** argv) {
  tune_heap();
  csl::driver::Interrupt interrupt{&g_stop, [] {
                                     std::signal(SIGINT, request_stop);
                                     std::signal(SIGTERM, request_stop);
                                   }};
  return csl::driver::run_main("cslc", std::cerr, [&] {
    return csl::driver::run_cslc(argc, argv, std::cout, std::cerr, std::move(interrupt));
  });
}
