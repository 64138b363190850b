#include <gtest/gtest.h>

#include <vector>

#include "harness/faults/DeliveryQueue.h"

namespace slamsim::harness {
namespace {

TEST(DeliveryQueueTest, DueMessagesGoStraightThrough) {
  DeliveryQueue queue;
  std::vector<int> got;
  queue.send(1.0, 1.0, [&] { got.push_back(1); });
  EXPECT_EQ(got, std::vector<int>{1});
  EXPECT_EQ(queue.pending(), 0u);
}

TEST(DeliveryQueueTest, LateMessagesArriveInArrivalOrderTiesInSendOrder) {
  DeliveryQueue queue;
  std::vector<int> got;
  queue.send(0.0, 0.5, [&] { got.push_back(1); });
  queue.send(0.1, 0.3, [&] { got.push_back(2); });
  queue.send(0.1, 0.5, [&] { got.push_back(3); });
  queue.release(0.2);
  EXPECT_TRUE(got.empty());
  queue.release(0.3);
  EXPECT_EQ(got, std::vector<int>{2});
  queue.release(0.5);
  EXPECT_EQ(got, (std::vector<int>{2, 1, 3}));
  EXPECT_EQ(queue.pending(), 0u);
}

// A message that is due while older ones are still held waits for them.
TEST(DeliveryQueueTest, ADueMessageDoesNotOvertakeHeldOnesThatAreAlsoDue) {
  DeliveryQueue queue;
  std::vector<int> got;
  queue.send(0.0, 0.4, [&] { got.push_back(1); });
  queue.send(0.5, 0.5, [&] { got.push_back(2); });
  EXPECT_EQ(got, (std::vector<int>{1, 2}));
}

TEST(DeliveryQueueTest, ArrivalWithinANanosecondOfTheStepIsDue) {
  DeliveryQueue queue;
  int got = 0;
  queue.send(0.0, 0.1 + 0.2, [&] { ++got; });
  queue.release(0.3);
  EXPECT_EQ(got, 1);
}

}  // namespace
}  // namespace slamsim::harness
