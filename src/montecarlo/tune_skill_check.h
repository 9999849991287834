#pragma once
// The tune file's searched parameters against the skill file (montecarlo/tune_file.h): each a
// numeric parameter of its `parameters:`, of the range's quantity, written as a plain scalar
// (best.yaml replaces its text), its value inside the range, and the skill loading with each
// bound. Fills each one's current value and its place; errors at the tune file's key.
#include "smp/diagnostics/diagnostics.h"
#include "smp/montecarlo/tune_file.h"

namespace smp::montecarlo {

void check_search_against_skill(TuneDefinition& tune, Diagnostics& d);

}  // namespace smp::montecarlo
