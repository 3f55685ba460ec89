// The programs' allocator policy: memory freed stays in the process for the next burst of work,
// and giveBackFreedMemory returns it to the system.

#include "common/memory_policy.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

#include "support/resident_memory.h"

namespace trajlab {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kGlibcMalloc = false;  // AddressSanitizer's allocator: mallopt has no effect
#elif defined(__GLIBC__)
constexpr bool kGlibcMalloc = true;
#else
constexpr bool kGlibcMalloc = false;
#endif

TEST(MemoryPolicy, FreedMemoryStaysInTheProcessUntilGivenBack) {
  if (!kGlibcMalloc) GTEST_SKIP() << "the policy is glibc's malloc's";
  keepFreedMemory();
  giveBackFreedMemory();
  const double before = anonymousMiB();
  // 64 blocks of 1 MiB, written (resident), then freed.
  {
    std::vector<std::unique_ptr<char[]>> blocks;
    for (int i = 0; i < 64; ++i) {
      blocks.emplace_back(new char[1 << 20]);
      std::memset(blocks.back().get(), i + 1, 1 << 20);
    }
  }
  const double kept = anonymousMiB();
  giveBackFreedMemory();
  const double givenBack = anonymousMiB();
  EXPECT_GT(kept - before, 60) << "freed, the blocks stay resident";
  EXPECT_LT(givenBack - before, 4) << "given back, they leave";
}

}  // namespace
}  // namespace trajlab
