#include "smp/skill/skill_settings.h"

#include "smp/config/field_reader.h"

namespace smp::skill {

const std::array<ParamSpec<SkillDefinition>, 4>& skill_settings_fields() {
  using P = SkillDefinition;
  static const std::array<ParamSpec<P>, 4> t{
      real("control_period", &P::control_period, Quantity::kTime, Range::open_closed(0, 0.1),
           "the control cycle's period"),
      integer("max_transitions_per_cycle", &P::max_transitions_per_cycle, Range::closed(1, 16),
              "transitions taken in one cycle at most"),
      real("bumpless_time", &P::bumpless_time, Quantity::kTime, Range::closed(0, 10),
           "time constant of the accommodation switch blend"),
      boolean("insertion", &P::insertion,
              "the skill inserts a part: its success claims the part seated, judged by ground "
              "truth (false: it only moves the tool, and has no goal)"),
  };
  return t;
}

void read_skill_settings(config::ValueReader& r, const YAML::Node& n, SkillDefinition& def) {
  config::FieldReadOptions o;
  o.prefix = "settings";
  o.naming = config::FieldNaming::kQuoted;
  config::read_fields(r, n, skill_settings_fields(), def, o);
}

}  // namespace smp::skill
