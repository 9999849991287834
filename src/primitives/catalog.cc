#include "smp/primitives/catalog.h"

#include <array>

#include "smp/primitives/accommodation.h"
#include "smp/primitives/correlation.h"
#include "smp/primitives/dither.h"
#include "smp/primitives/gravity_compensation.h"
#include "smp/primitives/guarded_move.h"
#include "smp/primitives/hole_centering.h"
#include "smp/primitives/low_pass.h"
#include "smp/primitives/orientation_hold.h"
#include "smp/primitives/spiral_search.h"
#include "smp/primitives/sweep.h"
#include "smp/primitives/tare.h"
#include "smp/primitives/threshold.h"
#include "smp/primitives/velocity.h"

namespace smp {

std::span<const PrimitiveInfo* const> primitive_catalog() {
  static const std::array<const PrimitiveInfo*, 16> all{
      &Velocity::describe(),        &Dither::describe(),        &GuardedMove::describe(),
      &Sweep::describe(),           &Correlation::describe(),   &Accommodation::describe(),
      &OrientationHold::describe(), &HoleCentering::describe(), &SpiralSearch::describe(),
      &ForceLimit::describe(),      &TorqueLimit::describe(),   &DistanceLimit::describe(),
      &Timeout::describe(),         &Tare::describe(),          &GravityCompensation::describe(),
      &LowPass::describe(),
  };
  return all;
}

const PrimitiveInfo* find_primitive(std::string_view type) {
  for (const PrimitiveInfo* info : primitive_catalog()) {
    if (info->type == type) return info;
  }
  return nullptr;
}

}  // namespace smp
