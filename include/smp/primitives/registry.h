#pragma once
// Every primitive type smp provides, in catalog order (the order `smp describe` and
// docs/primitives.md list them). The catalog (find_primitive, primitive_catalog) and the factory
// (build_primitive) are both generated from this one list: adding a type is one line here.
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

template <class... T>
struct TypeList {
  static constexpr std::size_t size = sizeof...(T);
};

using AllPrimitives =
    TypeList<Velocity, Dither, GuardedMove, Sweep, Correlation, Accommodation, OrientationHold,
             HoleCentering, SpiralSearch, ForceLimit, TorqueLimit, DistanceLimit, RotationLimit,
             Timeout, Tare, GravityCompensation, LowPass>;

}  // namespace smp
