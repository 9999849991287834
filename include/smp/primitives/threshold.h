#pragma once
// The threshold terminations, one header each: ForceLimit (N), TorqueLimit (N m),
// DistanceLimit (m), RotationLimit (rad), Timeout (s); what they share is in threshold_base.h.
#include "smp/primitives/distance_limit.h"
#include "smp/primitives/force_limit.h"
#include "smp/primitives/rotation_limit.h"
#include "smp/primitives/timeout.h"
#include "smp/primitives/torque_limit.h"
