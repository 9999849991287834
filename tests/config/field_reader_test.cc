#include "smp/config/field_reader.h"

#include <gtest/gtest.h>

#include "smp/config/yaml_text.h"

namespace smp::config {
namespace {

enum class Shape { kRound, kSquare };

// One field of every kind.
struct Example {
  double length = 0.01;                    // m
  Vec3 offset = Vec3(1, 2, 3);             // m
  Vec6 noise = Vec6::Zero();               // N, N m
  Array5 imp{0.9, 0.95, 0.001, 0.5, 2.0};  // 1, 1, m, 1, 1
  std::uint64_t seed = 7;
  std::string name;
  int count = 3;
  bool on = false;
  Shape shape = Shape::kRound;
};

}  // namespace
}  // namespace smp::config

template <>
struct smp::ChoiceNames<smp::config::Shape> {
  static constexpr std::array<std::string_view, 2> names{"round", "square"};
};

namespace smp::config {
namespace {

constexpr std::array<ArrayElement, 5> kImp{
    {{"dmin", Quantity::kDimensionless, {0, 1, true, true}},
     {"dmax", Quantity::kDimensionless, {0, 1, true, true}},
     {"width", Quantity::kLength, Range::positive()},
     {"midpoint", Quantity::kDimensionless, {0, 1, true, true}},
     {"power", Quantity::kDimensionless, Range::closed(1, 1e9)}}};

const std::array<ParamSpec<Example>, 9>& example_fields() {
  using P = Example;
  static const std::array<ParamSpec<P>, 9> t{
      real("length", &P::length, Quantity::kLength, Range::open_closed(0, 0.1), "a length", true),
      vector3("offset", &P::offset, Quantity::kLength, Range::any(), "an offset"),
      wrench6("noise", &P::noise, Quantity::kForce, Quantity::kTorque, Range::non_negative(),
              "noise"),
      array5("imp", &P::imp, kImp, "an impedance"),
      uint64("seed", &P::seed, "a seed"),
      text("name", &P::name, "a name"),
      integer("count", &P::count, Range::closed(1, 16), "a count"),
      boolean("on", &P::on, "a switch"),
      choice<&P::shape>("shape", "a shape"),
  };
  return t;
}

struct Read {
  Example value;
  Diagnostics d;
  std::vector<std::string_view> missing;
  std::vector<std::string> messages() const {
    std::vector<std::string> v;
    for (const Diagnostic& x : d.all()) v.push_back(x.text());
    return v;
  }
};

FieldReadOptions in_section(const std::string& prefix) {
  FieldReadOptions o;
  o.prefix = prefix;
  return o;
}

Read read(const std::string& text, const FieldReadOptions& o = in_section("ex")) {
  Read out;
  const auto root = parse_yaml(text, "f.yaml", out.d);
  EXPECT_TRUE(root);
  ValueReader r("f.yaml", out.d);
  out.missing = read_fields(r, *root, example_fields(), out.value, o);
  return out;
}

TEST(FieldReader, ReadsEveryKindWithUnits) {
  const Read r = read(
      "length: 20 mm\noffset: [1 mm, 0, -2 mm]\nnoise: {force: [0.1 N, 0, 0], torque: [0, 0, 2 N "
      "mm]}\n"
      "imp: [0.8, 0.9, 0.5 mm, 0.4, 3]\nseed: 18446744073709551615\nname: cell\ncount: 16\non: "
      "true\n"
      "shape: square\n");
  ASSERT_FALSE(r.d.has_errors()) << r.d.text();
  EXPECT_TRUE(r.missing.empty());
  EXPECT_DOUBLE_EQ(r.value.length, 0.02);
  EXPECT_DOUBLE_EQ(r.value.offset.z(), -2e-3);
  EXPECT_DOUBLE_EQ(r.value.noise[0], 0.1);
  EXPECT_DOUBLE_EQ(r.value.noise[5], 2e-3);
  EXPECT_DOUBLE_EQ(r.value.imp[2], 0.5e-3);
  EXPECT_EQ(r.value.seed, 18446744073709551615u);
  EXPECT_EQ(r.value.name, "cell");
  EXPECT_EQ(r.value.count, 16);
  EXPECT_TRUE(r.value.on);
  EXPECT_EQ(r.value.shape, Shape::kSquare);
}

TEST(FieldReader, PartialVectorsAndWrenchesKeepTheRest) {
  const Read r = read("length: 1 mm\noffset: {y: 5 mm}\nnoise: {torque: {z: 0.5 N m}}\n");
  ASSERT_FALSE(r.d.has_errors()) << r.d.text();
  EXPECT_EQ(r.value.offset, Vec3(1, 0.005, 3));
  Vec6 noise = Vec6::Zero();
  noise[5] = 0.5;
  EXPECT_EQ(r.value.noise, noise);
  EXPECT_EQ(r.value.seed, 7u);  // left out: the struct's value
}

TEST(FieldReader, RequiredFieldsLeftOutAreReturned) {
  const Read r = read("count: 2\n");
  EXPECT_FALSE(r.d.has_errors());
  ASSERT_EQ(r.missing.size(), 1u);
  EXPECT_EQ(r.missing[0], "length");
}

TEST(FieldReader, EveryProblemIsAtItsNode) {
  const Read r = read(
      "lenght: 1 mm\n"                   // 1: unknown key
      "length: 1 N\n"                    // 2: wrong unit
      "offset: [1, 2]\n"                 // 3: wrong shape
      "noise: {force: [0, -1 N, 0]}\n"   // 4: a component out of range
      "imp: [0.5, 1.5, 1 mm, 0.5, 2]\n"  // 5: an element out of range
      "seed: -4\n"                       // 6: negative seed
      "name: [a, b]\n"                   // 7: not text
      "count: 17\n"                      // 8: out of range
      "on: yes please\n"                 // 9: not a boolean
      "shape: sqare\n");                 // 10: not a choice
  const std::vector<std::string> want{
      "f.yaml:1:1: error: ex: unknown key 'lenght'; did you mean 'length'?",
      "f.yaml:2:9: error: ex.length: expected a length such as '16 mm', got a force ('1 N')",
      "f.yaml:3:9: error: ex.offset: expected a 3-vector [x, y, z] of length values such as [0, 0, "
      "'16 mm'] or a mapping of some of x, y, z, got a list of 2",
      "f.yaml:4:8: error: ex.noise.force[1] = -1 N is out of range [0, inf) N",
      "f.yaml:5:6: error: ex.imp[1] (dmax) = 1.5 is out of range (0, 1)",
      "f.yaml:6:7: error: ex.seed = -4 is out of range [0, 2^64 - 1]",
      "f.yaml:7:7: error: ex.name: expected text, got a list of 2",
      "f.yaml:8:8: error: ex.count = 17 is out of range [1, 16]",
      "f.yaml:9:5: error: ex.on: expected true or false, got 'yes please'",
      "f.yaml:10:8: error: ex.shape: expected 'round' or 'square', got 'sqare'; did you mean "
      "'square'?",
  };
  EXPECT_EQ(r.messages(), want);
  EXPECT_DOUBLE_EQ(r.value.length, 0.01);  // a bad value leaves the field as it was
  EXPECT_EQ(r.value.count, 3);
}

TEST(FieldReader, QuotedNamingAndOtherKeys) {
  std::vector<std::string> others;
  FieldReadOptions o = in_section("settings");
  o.naming = FieldNaming::kQuoted;
  o.other_keys = {"extra"};
  o.other = [&](const MapEntry& e) { others.push_back(e.key); };
  const Read r = read("extra: 1\nlength: 0.5\n", o);
  EXPECT_EQ(others, std::vector<std::string>{"extra"});
  ASSERT_EQ(r.d.all().size(), 1u);
  EXPECT_EQ(r.d.all()[0].text(),
            "f.yaml:2:9: error: settings: 'length' = 0.5 m is out of range (0, 0.1] m");
}

TEST(FieldReader, AnOverridesReaderPutsItsMessagesAtTheSet) {
  Diagnostics d;
  const auto root = parse_yaml("length: 0.5\n", "f.yaml", d);
  ASSERT_TRUE(root);
  ValueReader file("f.yaml", d), set("--set ex.length=0.5", d, false);
  FieldSources sources;
  sources.override_with("ex.length", set);
  Example e;
  FieldReadOptions o = in_section("ex");
  o.sources = &sources;
  read_fields(file, *root, example_fields(), e, o);
  ASSERT_EQ(d.all().size(), 1u);
  EXPECT_EQ(d.all()[0].text(),
            "--set ex.length=0.5: error: ex.length = 0.5 m is out of range (0, 0.1] m");
  EXPECT_EQ(sources.where("ex.length", {}).file, "--set ex.length=0.5");
  EXPECT_EQ(sources.where("ex.offset", {"x", 9, 9}).file, "--set ex.length=0.5");  // its section
  EXPECT_EQ(sources.where("other.field", {"x", 9, 9}).line, 9);                    // the fallback
}

TEST(Fields, CheckFieldsNamesTheFirstBadField) {
  Example e;
  EXPECT_FALSE(check_fields("ex", example_fields(), e));
  e.imp[4] = 0.5;
  e.noise[3] = std::numeric_limits<double>::quiet_NaN();
  const auto p = check_fields("ex", example_fields(), e);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "ex.noise");
  EXPECT_EQ(p->message, "ex.noise.torque[0] = nan is not a finite number");
  e.noise[3] = 0;
  EXPECT_EQ(check_fields("ex", example_fields(), e)->message,
            "ex.imp[4] (power) = 0.5 is out of range [1, 1e+09]");
}

// A constructor's check (validate_fields) is the reader's: the same first bad field and the same
// words, infinity refused even where the range is open to it (params.h's own checker once took
// it), and the wrench and the 5 numbers checked too (that checker skipped them).
TEST(Fields, AConstructorRefusesWhatTheReaderRefusesInItsWords) {
  Example e;
  const auto& table = example_fields();
  const std::span<const ParamSpec<Example>> specs(table.data(), table.size());
  EXPECT_NO_THROW(validate_fields("ex", specs, e));
  e.noise[0] = std::numeric_limits<double>::infinity();  // range [0, inf): inf is "in" it
  try {
    validate_fields("ex", specs, e);
    FAIL() << "an infinite noise was taken";
  } catch (const ParamError& x) {
    EXPECT_EQ(x.param(), "noise");
    EXPECT_EQ(x.detail(), ".force[0] = inf is not a finite number");
    EXPECT_EQ(check_fields("ex", table, e)->message, "ex.noise.force[0] = inf is not a finite number");
  }
  e.noise[0] = 0;
  e.imp[4] = 0.5;
  EXPECT_THROW(validate_fields("ex", specs, e), ParamError);
}

TEST(Fields, ValuesAreShownWithTheirUnits) {
  const auto& t = example_fields();
  EXPECT_EQ(value_text(t[2].info, t[2].info.default_value),
            "{force: [0, 0, 0] N, torque: [0, 0, 0] N m}");
  EXPECT_EQ(value_text(t[3].info, t[3].info.default_value), "[0.9, 0.95, 0.001 m, 0.5, 2]");
  EXPECT_EQ(value_text(t[4].info, t[4].info.default_value), "7");
  EXPECT_EQ(value_text(t[5].info, t[5].info.default_value), "none");
  EXPECT_EQ(value_text(t[8].info, t[8].info.default_value), "round");
}

}  // namespace
}  // namespace smp::config
