#pragma once
// A fixture for testing the skill loader's passes one at a time: parse a small text into a
// SkillFileSchema, then run the pass under test and read the messages it gave.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "skill/passes.h"
#include "smp/config/yaml_text.h"

namespace smp {

class PassTest : public ::testing::Test {
 protected:
  // Pass 1 on `text` (asserted to be valid YAML).
  skill::SkillFileSchema parse(const std::string& text) {
    const auto root = config::parse_yaml(text, "t.yaml", d_);
    EXPECT_TRUE(root) << d_.text();
    auto schema = root ? skill::parse_skill_file(*root, c_) : std::nullopt;
    return schema ? std::move(*schema) : skill::SkillFileSchema{};
  }
  // Passes 1 to 3b: the instances of `text`, with its parameters read.
  skill::SkillFileSchema parse_and_read_instances(const std::string& text) {
    auto schema = parse(text);
    skill::desugar(schema);
    skill::read_skill_parameters(schema.parameters, {}, c_);
    skill::read_instances(schema, c_, def_, places_);
    return schema;
  }
  // Every message so far, "t.yaml:L:C: error: ...", in order.
  std::vector<std::string> messages() const {
    std::vector<std::string> v;
    for (const Diagnostic& m : d_.all()) v.push_back(m.text());
    return v;
  }

  Diagnostics d_;
  skill::SkillFileContext c_{"t.yaml", d_};
  skill::SkillDefinition def_;
  skill::ParamPlaces places_;
};

}  // namespace smp
