// `smp ursim --fault KIND@SECONDS`: what is read, and what is refused with a reason.
#include "smp/ursim/fault_plan.h"

#include <gtest/gtest.h>

namespace smp::ursim {
namespace {

TEST(InjectedFault, ReadsEachKindAndItsTime) {
  for (const InjectedFaultKind kind :
       {InjectedFaultKind::kEmergencyStop, InjectedFaultKind::kProtectiveStop,
        InjectedFaultKind::kRtdeStop, InjectedFaultKind::kRtdeClose,
        InjectedFaultKind::kReverseClose}) {
    const std::string text = std::string(injected_fault_name(kind)) + "@1.25";
    std::string why;
    const auto f = parse_injected_fault(text, &why);
    ASSERT_TRUE(f) << text << ": " << why;
    EXPECT_EQ(f->kind, kind);
    EXPECT_EQ(f->at, 1.25);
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
