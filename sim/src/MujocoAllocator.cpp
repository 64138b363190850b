#include "sim/MujocoAllocator.h"

#include <mujoco/mujoco.h>
#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>

namespace slamsim::sim {
namespace {

constexpr size_t kHugePage = size_t{2} << 20;
constexpr size_t kHeader = 64;  // keeps the returned block 64-byte aligned

// The block handed to MuJoCo starts kHeader bytes into the allocation; the word just before it
// remembers the allocation's start for free().
void* allocate(size_t size) {
  const bool huge = size >= kHugePage;
  const size_t alignment = huge ? kHugePage : kHeader;
  size_t total = size + kHeader;
  if (huge) total = (total + kHugePage - 1) / kHugePage * kHugePage;
  void* base = nullptr;
  if (posix_memalign(&base, alignment, total) != 0) return nullptr;
  if (huge) madvise(base, total, MADV_HUGEPAGE);  // a hint; ignored where THP is off
  char* block = static_cast<char*>(base) + kHeader;
  reinterpret_cast<void**>(block)[-1] = base;
  return block;
}

void release(void* block) {
  if (block != nullptr) std::free(reinterpret_cast<void**>(block)[-1]);
}

}  // namespace

void installMujocoAllocator() {
  static const bool installed = [] {
    mju_user_malloc = allocate;
    mju_user_free = release;
    return true;
  }();
  (void)installed;
}

}  // namespace slamsim::sim
