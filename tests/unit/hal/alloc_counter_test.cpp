#include "socnav/hal/alloc_counter.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <vector>

namespace socnav::hal {
namespace {

TEST(AllocCounter, SeesADeliberateNew) {
  alloc::Scope scope;
  auto value = std::make_unique<int>(42);
  EXPECT_EQ(*value, 42);
  EXPECT_EQ(scope.allocations(), 1u);
  EXPECT_GE(scope.bytes(), sizeof(int));
}

TEST(AllocCounter, SeesAVectorGrowing) {
  alloc::Scope scope;
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) v.push_back(i);
  EXPECT_GE(scope.allocations(), 2u);  // at least the first buffer and one regrowth
}

TEST(AllocCounter, SeesMallocWhereItIsCounted) {
  if (!alloc::counts_malloc()) GTEST_SKIP() << "malloc is the sanitizer's in this build";
  alloc::Scope scope;
  void* p = std::malloc(64);
  ASSERT_NE(p, nullptr);
  std::free(p);
  EXPECT_EQ(scope.allocations(), 1u);
  EXPECT_EQ(scope.bytes(), 64u);
}

TEST(AllocCounter, CountsNothingWhenNothingIsAllocated) {
  alloc::Scope scope;
  int stack_array[16] = {};
  for (int i = 0; i < 16; ++i) stack_array[i] = i * i;
  EXPECT_EQ(stack_array[15], 225);
  EXPECT_EQ(scope.allocations(), 0u);
}

}  // namespace
}  // namespace socnav::hal
