#pragma once
// Where in an MJCF file (or its includes) MuJoCo's compiled bodies and geoms were written, for
// messages that name the line: MuJoCo 2.2 keeps no source lines in an mjModel. Setup only (it
// reads the files again: called on the way to a refusal).
#include <mujoco/mujoco.h>

#include <string>

namespace smp::sim {

// "FILE:LINE:COLUMN" of geom `geom` of `m`, compiled from `file`; "FILE" alone when the text's
// bodies and geoms do not match the model's one for one (a <composite> makes its own) or a file
// cannot be read again.
std::string mjcf_geom_place(const std::string& file, const mjModel* m, int geom);

}  // namespace smp::sim
