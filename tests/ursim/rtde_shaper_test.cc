// The injected link faults, cycle by cycle: a drop sends nothing in its window, a repeat sends
// the state the window began with (its timestamp too), a delay sends nothing for the delay,
// then each cycle's state that many cycles late; outside the windows every state goes out.
#include "smp/ursim/rtde_shaper.h"

#include <gtest/gtest.h>

namespace smp::ursim {
namespace {

ControllerState at_cycle(std::uint64_t c) {
  ControllerState s;
  s.timestamp = 60.0 + static_cast<double>(c) * kControllerPeriod;
  return s;
}

double time_of(std::uint64_t c) { return 60.0 + static_cast<double>(c) * kControllerPeriod; }

TEST(RtdeShaper, ADropSendsNothingInItsWindow) {
  RtdeShaper shaper;
  RtdeImpairment i;
  i.drop_from = time_of(10);
  i.drop_until = time_of(15);  // cycles 10-14
  for (std::uint64_t c = 1; c < 30; ++c) {
    const ControllerState* sent = shaper.shape(c, at_cycle(c), i);
    if (c >= 10 && c < 15) {
      EXPECT_EQ(sent, nullptr) << c;
    } else {
      ASSERT_NE(sent, nullptr) << c;
      EXPECT_EQ(sent->timestamp, time_of(c));
    }
  }
}

TEST(RtdeShaper, ARepeatSendsTheFirstStateOfItsWindow) {
  RtdeShaper shaper;
  RtdeImpairment i;
  i.repeat_from = time_of(10);
  i.repeat_until = time_of(20);
  for (std::uint64_t c = 1; c < 30; ++c) {
    const ControllerState* sent = shaper.shape(c, at_cycle(c), i);
    ASSERT_NE(sent, nullptr) << c;
    EXPECT_EQ(sent->timestamp, time_of(c >= 10 && c < 20 ? 10 : c)) << c;
  }
}

TEST(RtdeShaper, ADelayIsAGapThenTheStreamThatFarBehind) {
  RtdeShaper shaper;
  RtdeImpairment i;
  i.delay_from = time_of(10);
  i.delay = 4 * kControllerPeriod;  // 8 ms
  for (std::uint64_t c = 1; c < 100; ++c) {
    const ControllerState* sent = shaper.shape(c, at_cycle(c), i);
    if (c < 10) {
      ASSERT_NE(sent, nullptr);
      EXPECT_EQ(sent->timestamp, time_of(c));
    } else if (c < 14) {
      EXPECT_EQ(sent, nullptr) << c;  // the first late package is on its way
    } else {
      ASSERT_NE(sent, nullptr) << c;
      EXPECT_EQ(sent->timestamp, time_of(c - 4)) << c;  // never back in time: 10 follows 9
    }
  }
}

}  // namespace
}  // namespace smp::ursim
