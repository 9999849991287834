#include "smp/primitives/primitive_base.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace smp {
namespace {

// A primitive declared only through PrimitiveBase: a velocity along x that grows at `rate`,
// m/s^2, up to `top`, m/s.
struct RampParams {
  double rate = 0.0;  // m/s^2
  double top = 0.1;   // m/s
  Frame frame = Frame::kTool;
};

class Ramp final : public PrimitiveBase<Ramp, RampParams> {
 public:
  static constexpr auto kSensing =
      std::to_array<SensingInfo>({{"speed", Quantity::kVelocity}, {"elapsed", Quantity::kTime}});
  static constexpr std::size_t kSpeed = slot(kSensing, "speed");
  static constexpr std::size_t kElapsed = slot(kSensing, "elapsed");
  static TypeDescription<Params> description() {
    using P = Params;
    return {.type = "ramp",
            .summary = "velocity growing at a rate",
            .params = {real("rate", &P::rate, Quantity::kDimensionless, Range::positive(),
                            "growth rate", true),
                       real("top", &P::top, Quantity::kVelocity, Range::closed(0, 1), "top speed"),
                       choice<&P::frame>("frame", "frame of the ramp")}};
  }
  explicit Ramp(const Params& p) : PrimitiveBase(p) {
    if (p_.top < p_.rate * 1e-3) reject("top", "is below one cycle's growth");
  }
  void reset(const Signals& s) noexcept override {
    out_ = Output{};
    t0_ = s.t;
  }
  void step(const Signals& s) noexcept override {
    const double speed = std::min(p_.top, p_.rate * (s.t - t0_));
    out_.twist = Twist(Vec3(speed, 0, 0), Vec3::Zero());
    out_.sensing[kSpeed] = speed;
    out_.sensing[kElapsed] = s.t - t0_;
  }

 private:
  double t0_ = 0.0;
};

// A sensing type that names an action sink anyway: a sensing output has none.
struct MeterParams {
  double gain = 1.0;
};
class Meter final : public PrimitiveBase<Meter, MeterParams> {
 public:
  static TypeDescription<Params> description() {
    return {.type = "meter",
            .summary = "reads nothing",
            .output = OutputKind::kSensing,
            .sink = ActionSink::kReference,
            .params = {
                real("gain", &MeterParams::gain, Quantity::kDimensionless, Range::any(), "gain")}};
  }
  explicit Meter(const Params& p) : PrimitiveBase(p) {}
  void reset(const Signals&) noexcept override {}
  void step(const Signals&) noexcept override {}
};

static_assert(Ramp::kSpeed == 0 && Ramp::kElapsed == 1, "slots follow the list");
static_assert(Meter::kSensing.empty(), "a type without sensing outputs declares none");

TEST(PrimitiveBase, DescribesTheTypeFromItsOneDescription) {
  const PrimitiveInfo& info = Ramp::describe();
  EXPECT_EQ(&info, &Ramp::describe());  // built once
  EXPECT_EQ(info.type, "ramp");
  EXPECT_EQ(info.summary, "velocity growing at a rate");
  EXPECT_TRUE(info.inputs.empty());
  EXPECT_EQ(info.output, OutputKind::kAction);
  EXPECT_EQ(info.sink, ActionSink::kCommand);
  EXPECT_EQ(info.sensing_outputs, (std::vector<SensingInfo>{{"speed", Quantity::kVelocity},
                                                            {"elapsed", Quantity::kTime}}));
  EXPECT_TRUE(info.events.empty());
  ASSERT_EQ(info.params.size(), 3u);
  ASSERT_EQ(Ramp::param_specs().size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(Ramp::param_specs()[i].info.name, info.params[i].name);
  EXPECT_EQ(info.params[0].name, "rate");
  EXPECT_TRUE(info.params[0].required);
  EXPECT_EQ(std::get<double>(info.params[1].default_value), 0.1);
  EXPECT_EQ(info.params[2].type, ParamType::kChoice);

  EXPECT_EQ(Meter::describe().sink, ActionSink::kNone);
  EXPECT_TRUE(Meter::describe().sensing_outputs.empty());
}

TEST(PrimitiveBase, TheConstructorValidatesAgainstTheTableBeforeTheTypesOwnChecks) {
  try {
    Ramp r({.rate = 0.0, .top = -1.0});  // both bad: the table's check of `rate` comes first
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_EQ(e.type(), "ramp");
    EXPECT_EQ(e.param(), "rate");
    EXPECT_STREQ(e.what(), "ramp: parameter 'rate' = 0 is out of range (0, inf)");
  }
  try {
    Ramp r({.rate = 200.0, .top = 0.1});
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_STREQ(e.what(), "ramp: parameter 'top' is below one cycle's growth");
  }
}

TEST(PrimitiveBase, GivesInfoAndParamsAndWritesNamedSlots) {
  Ramp r({.rate = 0.5, .top = 0.2, .frame = Frame::kTask});
  const Primitive& as_primitive = r;
  EXPECT_EQ(&as_primitive.info(), &Ramp::describe());
  EXPECT_EQ(r.params().rate, 0.5);
  EXPECT_EQ(r.params().frame, Frame::kTask);
  Signals s;
  s.t = 1.0;
  r.reset(s);
  s.t = 1.2;
  r.step(s);
  EXPECT_DOUBLE_EQ(r.output().sensing[Ramp::kSpeed], 0.5 * 0.2);
  EXPECT_DOUBLE_EQ(r.output().sensing[Ramp::kElapsed], 0.2);
  EXPECT_TRUE(std::isnan(r.output().sensing[2]));  // no third output
}

}  // namespace
}  // namespace smp
