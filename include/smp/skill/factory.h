#pragma once
// Builds a primitive from its definition (setup only). `bound` holds the built instances named
// by the definition's bindings, `bus` the cycle's signal bus, `wrench_in` the wrench a sensing-
// chain primitive conditions (ignored by the others). All of them must outlive the primitive.
#include <memory>
#include <span>

#include "smp/skill/definition.h"

namespace smp::skill {

// @throw ParamError when the parameters or bindings are invalid (the constructor's checks).
std::unique_ptr<Primitive> build_primitive(const InstanceDef& def, std::span<Primitive* const> bound,
                                           const Signals& bus, const Wrench& wrench_in);

}  // namespace smp::skill
