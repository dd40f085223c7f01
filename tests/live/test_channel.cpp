// The channel between a live session's control thread and its server.
#include <stride/live/channel.hpp>
#include <stride/testing/allocation_counter.hpp>

#include <gtest/gtest.h>

#include <array>
#include <thread>
#include <vector>

namespace stride::live {
namespace {

TEST(Channel, TheControlSideDoesNotAllocate) {
  Channel ch;
  ch.setShape(200, 2);
  State state;
  std::vector<double> row(200, 1.5);
  const std::array<const char*, 2> texts{"Solved", "Solved"};
  Command c;
  c.kind = CommandKind::Set;
  ch.submit(c);
  Reply r;
  long allocations = 0;
  {
    testing::AllocationCounter counter;
    for (int k = 0; k < 100; ++k) {
      Command taken;
      ch.nextCommand(taken);
      ch.reply(r);
      ch.publish(k, 0.005 * k, false, false, row, texts);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  ASSERT_TRUE(ch.takeState(state));
  EXPECT_EQ(state.cycle, 99);
  EXPECT_EQ(state.row.size(), 200u);
  EXPECT_STREQ(state.texts[1].data(), "Solved");
  EXPECT_FALSE(ch.takeState(state));  // nothing new since
}

TEST(Channel, ARingRefusesWhenFullAndKeepsTheOrder) {
  Ring<int, 4> ring;
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.push(i));
  EXPECT_FALSE(ring.push(99));
  for (int i = 0; i < 4; ++i) {
    int v = -1;
    EXPECT_TRUE(ring.pop(v));
    EXPECT_EQ(v, i);
  }
  int v = 0;
  EXPECT_FALSE(ring.pop(v));
}

TEST(Channel, CommandsCrossThreadsInOrder) {
  Channel ch;
  constexpr int kCommands = 5000;
  std::thread server([&ch] {
    for (int i = 0; i < kCommands;) {
      Command c;
      c.id = i;
      if (ch.submit(c)) ++i;
      else std::this_thread::yield();
    }
  });
  int next = 0;
  while (next < kCommands) {
    Command c;
    if (!ch.nextCommand(c)) continue;
    ASSERT_EQ(c.id, next);
    ++next;
  }
  server.join();
}

}  // namespace
}  // namespace stride::live
