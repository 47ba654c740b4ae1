// UninitializedVector: grows without writing, and otherwise behaves as
// std::vector (values given are written, copies compare equal).
#include "core/util/default_init_allocator.h"

#include <cstring>

#include <gtest/gtest.h>

namespace reyes {
namespace {

TEST(UninitializedVector, ValuesGivenAreWritten) {
  UninitializedVector<float> v;
  v.assign(5, 2.5f);
  EXPECT_EQ(v, (UninitializedVector<float>{2.5f, 2.5f, 2.5f, 2.5f, 2.5f}));
  v.resize(8, -1.0f);
  EXPECT_EQ(v[7], -1.0f);
  const UninitializedVector<float> copy = v;
  EXPECT_EQ(copy, v);
}

TEST(UninitializedVector, GrowingKeepsWhatWasThereAndLeavesTheRestToTheCaller) {
  UninitializedVector<unsigned char> v(4, 7);
  v.resize(1 << 16);  // no value: the new bytes are for the caller to write
  EXPECT_EQ(v.size(), size_t(1) << 16);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(v[size_t(i)], 7);
  std::memset(v.data() + 4, 9, v.size() - 4);
  EXPECT_EQ(v.back(), 9);
}

}  // namespace
}  // namespace reyes
