#pragma once
// What every primitive type shares, written once (CRTP). A type declares its Params struct, a
// TypeDescription (type name, summary, ports, output, events, parameter table) and, if it has
// any, its named sensing outputs kSensing; PrimitiveBase gives it describe() and info(),
// param_specs(), params(), and a constructor that validates the Params against the table
// before the type's own checks run. Everything here is setup; step() stays the type's own.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "smp/config/fields.h"
#include "smp/primitives/primitive.h"

namespace smp {

// What one primitive type says about itself, once. Sensing outputs come from its kSensing.
template <class P>
struct TypeDescription {
  std::string_view type = {};     // skill-file name, "dither"
  std::string_view summary = {};  // one line
  std::vector<PortInfo> inputs = {};
  OutputKind output = OutputKind::kAction;
  ActionSink sink = ActionSink::kCommand;  // ignored for a sensing output (which has no sink)
  EventSet events = {};                    // every event the type can raise
  std::vector<ParamSpec<P>> params = {};   // in the order files, docs and `smp describe` use
};

// The slot of the sensing output called `name`: a name that is not in the list does not compile.
template <std::size_t N>
consteval std::size_t slot(const std::array<SensingInfo, N>& outputs, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i) {
    if (outputs[i].name == name) return i;
  }
  throw "no sensing output has this name";
}

template <class Derived, class P>
class PrimitiveBase : public Primitive {
 public:
  using Params = P;
  // The sensing outputs (name, quantity) in slot order; a type that has some declares its own.
  static constexpr std::array<SensingInfo, 0> kSensing{};

  static const PrimitiveInfo& describe() { return table().info; }
  static std::span<const ParamSpec<P>> param_specs() { return table().specs; }
  const PrimitiveInfo& info() const noexcept final { return describe(); }
  const P& params() const noexcept { return p_; }

 protected:
  // @throw ParamError naming the first parameter its table refuses.
  explicit PrimitiveBase(const P& p) : p_(p) {
    config::validate_fields(type_name(), param_specs(), p_);
  }
  static std::string_view type_name() { return describe().type; }
  // A check of the type's own failed: @throw ParamError about `param`.
  [[noreturn]] static void reject(std::string_view param, std::string message) {
    throw ParamError(std::string(type_name()), std::string(param), std::move(message));
  }

  P p_;  // validated; a constructor may normalise it further

 private:
  struct Table {
    PrimitiveInfo info;
    std::vector<ParamSpec<P>> specs;
  };
  static Table make_table(TypeDescription<P> d) {
    constexpr auto& sensing = Derived::kSensing;
    static_assert(sensing.size() <= kMaxSensingOutputs, "more sensing outputs than Output holds");
    std::vector<ParamInfo> params;
    params.reserve(d.params.size());
    for (const ParamSpec<P>& s : d.params) params.push_back(s.info);
    const bool senses = d.output == OutputKind::kSensing;
    return {PrimitiveInfo{
                .type = d.type,
                .summary = d.summary,
                .inputs = std::move(d.inputs),
                .output = d.output,
                .sink = senses ? ActionSink::kNone : d.sink,
                .sensing_outputs = std::vector<SensingInfo>(sensing.begin(), sensing.end()),
                .events = d.events,
                .params = std::move(params),
            },
            std::move(d.params)};
  }
  static const Table& table() {
    static const Table t = make_table(Derived::description());
    return t;
  }
};

}  // namespace smp
