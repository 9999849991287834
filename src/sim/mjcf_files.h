#pragma once
// The files an MJCF part names, checked before MuJoCo opens any of them: its <include>s (read,
// and searched for what they name in turn) and the files of its assets (meshes, textures, height
// fields, skins). Each goes through the one bounded reader's checks: a pipe or a device there
// would hang MuJoCo's loader (it opens them itself), and an include of any size would bypass
// the model's bound. The geoms are counted in the text, so that a model too large for the cell
// is refused in milliseconds, not after a minute in MuJoCo's compiler. Setup only.
#include <string>

namespace smp::sim {

// `field` names the world file's key in messages ("mjcf.file").
// @throw std::invalid_argument "FIELD: PATH: is a pipe, not ...", "... bytes, more than ...",
// "FIELD: FILE has N geoms (with its includes), more than the M a part may have".
void check_mjcf_files(const std::string& file, const std::string& field);

}  // namespace smp::sim
