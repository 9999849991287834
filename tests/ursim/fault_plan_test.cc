// `smp ursim --fault KIND@SECONDS`: what is read, and what is refused with a reason.
#include "smp/ursim/fault_plan.h"

#include <gtest/gtest.h>

namespace smp::ursim {
namespace {

TEST(InjectedFault, ReadsEachKindAndItsTime) {
  EXPECT_EQ(injected_fault_kinds().size(), 13u);
  for (const InjectedFaultKind kind : injected_fault_kinds()) {
    const std::string text = std::string(injected_fault_name(kind)) + "@1.25";
    std::string why;
    const auto f = parse_injected_fault(text, &why);
    ASSERT_TRUE(f) << text << ": " << why;
    EXPECT_EQ(f->kind, kind);
    EXPECT_EQ(f->at, 1.25);
  }
}

TEST(InjectedFault, ReadsAValueWhereTheKindTakesOne) {
  std::string why;
  const auto drop = parse_injected_fault("rtde_drop@1.5:0.03", &why);
  ASSERT_TRUE(drop) << why;
  EXPECT_EQ(drop->at, 1.5);
  EXPECT_EQ(drop->value, 0.03);  // s
  EXPECT_EQ(parse_injected_fault("rtde_delay@1", &why)->value, 0.005);  // the default
  EXPECT_EQ(parse_injected_fault("ft_bias@2:-20", &why)->value, -20.0);  // N
  for (const char* text : {"emergency_stop@1:3", "rtde_delay@1:0.5", "rtde_drop@1:0",
                           "ft_saturate@1:-5", "ft_bias@1:x"}) {
    EXPECT_FALSE(parse_injected_fault(text, &why)) << text;
    EXPECT_NE(why.find(text), std::string::npos) << text << ": " << why;
  }
}

TEST(InjectedFault, RefusesWhatIsNotKindAtSeconds) {
  for (const char* text : {"rtde_stop", "rtde_stop@", "rtde_stop@-1", "rtde_stop@nan",
                           "rtde_stop@1e9", "rtde_stop@1s", "cable_cut@1", "@1"}) {
    std::string why;
    EXPECT_FALSE(parse_injected_fault(text, &why)) << text;
    EXPECT_NE(why.find(text), std::string::npos) << text << ": " << why;
  }
  std::string why;
  parse_injected_fault("cable_cut@1", &why);
  EXPECT_NE(why.find("rtde_close"), std::string::npos) << why;  // the kinds there are
}

}  // namespace
}  // namespace smp::ursim
