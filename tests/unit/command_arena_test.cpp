// CommandArena and CommandRecorder: alignment, growth, reuse after reset, strided copies,
// and allocation failure becoming a sticky recording error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "capture/command_arena.h"
#include "capture/command_recorder.h"

namespace {

TEST(CommandArena, AllocationsAreAlignedAndDistinct) {
  pom::CommandArena arena;
  std::vector<uint8_t*> seen;
  for (size_t align : {1, 2, 4, 8, 16, 64}) {
    for (size_t size : {1, 3, 17, 255}) {
      auto* p = static_cast<uint8_t*>(arena.allocate(size, align));
      ASSERT_NE(p, nullptr);
      EXPECT_EQ(reinterpret_cast<uintptr_t>(p) % align, 0u);
      std::memset(p, 0xab, size);  // ASan flags any overlap with a neighbour's bounds
      seen.push_back(p);
    }
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::adjacent_find(seen.begin(), seen.end()), seen.end());
}

TEST(CommandArena, GrowsPastTheFirstBlockAndKeepsOneBlockOnReset) {
  pom::CommandArena arena;
  for (int i = 0; i < 1000; ++i) ASSERT_NE(arena.allocate(1000, 8), nullptr);  // ~1 MB, many blocks
  EXPECT_GE(arena.bytes_used(), 1000u * 1000u);
  void* big = arena.allocate(10u << 20, 16);  // larger than any block so far
  ASSERT_NE(big, nullptr);
  arena.reset();
  EXPECT_EQ(arena.bytes_used(), 0u);
  EXPECT_FALSE(arena.failed());
  // The kept block serves the same amount again.
  for (int i = 0; i < 1000; ++i) ASSERT_NE(arena.allocate(1000, 8), nullptr);
}

TEST(CommandArena, CopiesArraysStringsBytesAndStridedElements) {
  pom::CommandArena arena;
  const uint32_t values[5] = {1, 2, 3, 4, 5};
  const uint32_t* copy = arena.copy_array(values, 5);
  ASSERT_NE(copy, nullptr);
  EXPECT_NE(copy, values);
  EXPECT_EQ(std::vector<uint32_t>(copy, copy + 5), std::vector<uint32_t>(values, values + 5));
  EXPECT_EQ(arena.copy_array(values, 0), nullptr);
  EXPECT_EQ(arena.copy_array<uint32_t>(nullptr, 3), nullptr);
  EXPECT_STREQ(arena.copy_string("label"), "label");
  EXPECT_EQ(arena.copy_string(nullptr), nullptr);
  struct Wide {
    uint32_t value;
    uint32_t padding[3];
  };
  Wide wide[3] = {{7, {}}, {8, {}}, {9, {}}};
  const uint32_t* packed = arena.copy_strided(&wide[0].value, 3, sizeof(Wide));
  ASSERT_NE(packed, nullptr);
  EXPECT_EQ(packed[0], 7u);
  EXPECT_EQ(packed[1], 8u);
  EXPECT_EQ(packed[2], 9u);
}

TEST(CommandArena, LimitMakesAllocationFailSticky) {
  pom::CommandArena arena;
  arena.set_limit(64 * 1024);
  EXPECT_NE(arena.allocate(1024, 8), nullptr);
  EXPECT_EQ(arena.allocate(1u << 20, 8), nullptr);
  EXPECT_TRUE(arena.failed());
  EXPECT_EQ(arena.allocate(8, 8), nullptr) << "failure is sticky until reset";
  arena.reset();
  EXPECT_FALSE(arena.failed());
  EXPECT_NE(arena.allocate(8, 8), nullptr);
}

TEST(CommandRecorder, KeepsCommandsInOrder) {
  pom::CommandRecorder rec;
  for (uint32_t i = 0; i < 100; ++i) {
    auto* draw = rec.allocate<pom::CmdDraw>();
    ASSERT_NE(draw, nullptr);
    draw->vertexCount = i;
    rec.commit(draw);
  }
  EXPECT_EQ(rec.count(), 100u);
  uint32_t expected = 0;
  for (const pom::CommandHeader* c = rec.first(); c; c = c->next) {
    ASSERT_EQ(c->type, pom::CmdType::CmdDraw);
    EXPECT_EQ(static_cast<const pom::CmdDraw*>(c)->vertexCount, expected++);
  }
  EXPECT_EQ(expected, 100u);
}

TEST(CommandRecorder, OutOfMemoryIsStickyAndDropsTheCommand) {
  pom::CommandRecorder rec;
  rec.arena().set_limit(32 * 1024);
  auto* ok = rec.allocate<pom::CmdDraw>();
  ASSERT_NE(ok, nullptr);
  rec.commit(ok);
  auto* push = rec.allocate<pom::CmdPushConstants>();
  ASSERT_NE(push, nullptr);
  std::vector<uint8_t> huge(1 << 20);
  push->pValues = rec.arena().copy_bytes(huge.data(), huge.size());
  EXPECT_EQ(push->pValues, nullptr);
  rec.commit(push);
  EXPECT_EQ(rec.error(), VK_ERROR_OUT_OF_HOST_MEMORY);
  EXPECT_EQ(rec.count(), 1u) << "the command whose copy failed is not in the list";
  EXPECT_EQ(rec.allocate<pom::CmdDraw>(), nullptr);
  rec.reset();
  EXPECT_EQ(rec.error(), VK_SUCCESS);
  EXPECT_EQ(rec.count(), 0u);
}

}  // namespace
