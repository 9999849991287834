// Whether the controller follows the commands (ur/command_echo.h): its target speed is one of
// the last few commands, scaled by its speed scaling, within the tolerance; a controller that
// holds an old command while new ones go out is counted check after check.
#include "smp/ur/command_echo.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace smp::ur {
namespace {

TEST(CommandEcho, AControllerThatFollowsScaledAndLateIsFollowing) {
  CommandEcho echo;
  for (int k = 0; k < 50; ++k) {
    const double v = 0.001 * k;  // m/s, a ramp in x
    echo.sent({v, 0, 0, 0, 0, 0.01 * k});
    // The controller at half speed (its slider), three commands behind.
    const double late = 0.001 * std::max(0, k - 3);
    EXPECT_TRUE(echo.check({0.5 * late, 0, 0, 0, 0, 0.5 * 0.01 * std::max(0, k - 3)}, 0.5)) << k;
  }
  EXPECT_EQ(echo.unfollowed(), 0);
}

TEST(CommandEcho, AControllerHoldingAnOldCommandIsCountedUntilItFollowsAgain) {
  CommandEcho echo;
  for (int k = 0; k < 10; ++k) echo.sent({0.02, 0, 0, 0, 0, 0});
  EXPECT_TRUE(echo.check({0.02, 0, 0, 0, 0, 0}, 1.0));
  // The commands turn to -y; the controller goes on at +x.
  for (int k = 1; k <= 12; ++k) {
    echo.sent({0, -0.02, 0, 0, 0, 0});
    const bool follows = echo.check({0.02, 0, 0, 0, 0, 0}, 1.0);
    // Until the old command leaves the history (kHistory sent), it is still one of them.
    EXPECT_EQ(follows, k < CommandEcho::kHistory) << k;
  }
  EXPECT_EQ(echo.unfollowed(), 12 - CommandEcho::kHistory + 1);
  EXPECT_TRUE(echo.check({0, -0.0205, 0, 0, 0, 0}, 1.0));  // within 2 mm/s + 5 %
  EXPECT_EQ(echo.unfollowed(), 0);
  EXPECT_FALSE(echo.check({0, -0.025, 0, 0, 0, 0}, 1.0));  // 5 mm/s off: not
}

}  // namespace
}  // namespace smp::ur
