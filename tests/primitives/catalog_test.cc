#include "smp/primitives/catalog.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace smp {
namespace {

TEST(Catalog, EveryTypeIsUniqueAndFullyDescribed) {
  std::set<std::string_view> types;
  for (const PrimitiveInfo* info : primitive_catalog()) {
    SCOPED_TRACE(std::string(info->type));
    EXPECT_TRUE(types.insert(info->type).second) << "duplicate type";
    EXPECT_FALSE(info->summary.empty());
    EXPECT_LE(info->inputs.size(), 2u) << "Table 1: at most two inputs";
    EXPECT_LE(info->sensing_outputs.size(), kMaxSensingOutputs);
    EXPECT_EQ(info->sink == ActionSink::kNone, info->output == OutputKind::kSensing);
    std::set<std::string_view> names;
    for (const ParamInfo& p : info->params) {
      SCOPED_TRACE(std::string(p.name));
      EXPECT_TRUE(names.insert(p.name).second) << "duplicate parameter";
      EXPECT_FALSE(p.doc.empty());
      EXPECT_LE(p.range.min, p.range.max);
      EXPECT_EQ(p.type == ParamType::kChoice, !p.choices.empty());
    }
    EXPECT_EQ(find_primitive(info->type), info);
  }
  EXPECT_EQ(find_primitive("guarded_mov"), nullptr);
}

// A default that its own range refuses would make every file that omits the parameter fail.
TEST(Catalog, EveryDefaultIsValid) {
  for (const PrimitiveInfo* info : primitive_catalog()) {
    for (const ParamInfo& p : info->params) {
      SCOPED_TRACE(std::string(info->type) + "." + std::string(p.name));
      if (p.required) continue;
      const ParamValue& d = p.default_value;
      switch (p.type) {
        case ParamType::kReal: EXPECT_TRUE(p.range.contains(std::get<double>(d))); break;
        case ParamType::kVector3: EXPECT_TRUE(p.range.contains(std::get<Vec3>(d).norm())); break;
        case ParamType::kMatrix6: EXPECT_TRUE(std::get<Mat6>(d).allFinite()); break;
        case ParamType::kBoolean: EXPECT_TRUE(std::holds_alternative<bool>(d)); break;
        case ParamType::kInteger: EXPECT_TRUE(p.range.contains(std::get<int>(d))); break;
        case ParamType::kChoice:
          EXPECT_NE(std::find(p.choices.begin(), p.choices.end(), std::get<std::string_view>(d)),
                    p.choices.end());
          break;
        case ParamType::kWrench6:  // the world and sweep files' kinds: no primitive takes one
        case ParamType::kArray5:
        case ParamType::kUint64:
        case ParamType::kText: ADD_FAILURE() << "a primitive parameter of a file-only kind"; break;
      }
    }
  }
  const ParamInfo& threshold = find_primitive("correlation")->params[0];
  EXPECT_EQ(std::get<double>(threshold.default_value), 0.95);
  EXPECT_EQ(std::get<std::string_view>(find_primitive("velocity")->params[2].default_value), "tool");
}

TEST(Catalog, ClassesFollowTable1) {
  EXPECT_EQ(find_primitive("correlation")->primitive_class(), PrimitiveClass::kActiveSensing);
  EXPECT_EQ(find_primitive("accommodation")->primitive_class(), PrimitiveClass::kPerturbation);
  EXPECT_EQ(find_primitive("hole_centering")->primitive_class(), PrimitiveClass::kPerturbation);
  EXPECT_EQ(find_primitive("guarded_move")->primitive_class(), PrimitiveClass::kReactivePlanning);
  EXPECT_EQ(find_primitive("tare")->primitive_class(), PrimitiveClass::kSensorFusion);
  EXPECT_EQ(find_primitive("dither")->primitive_class(), PrimitiveClass::kComplexTrajectory);
}

}  // namespace
}  // namespace smp
