// Fuzzes the MJCF part loader (part.kind: mjcf): any text as the part's MJCF file must either
// give a part or be refused with a std::invalid_argument; never a crash, a hang or a model so
// large that MuJoCo's loader runs out of time or memory (the part's caps hold before it).
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "smp/sim/mjcf_part.h"

namespace {

// A folder of this process's own for the file (and anything it includes by a relative name),
// removed when the fuzzer exits.
struct MjcfFuzzFolder {
  std::string path;
  MjcfFuzzFolder() {
    path = (std::filesystem::temp_directory_path() / "mjcf_part_fuzz.XXXXXX").string();
    if (::mkdtemp(path.data()) == nullptr) std::abort();
  }
  ~MjcfFuzzFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

const std::string& mjcf_fuzz_folder() {
  static const MjcfFuzzFolder folder;
  return folder.path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = mjcf_fuzz_folder() + "/part.xml";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  smp::geometry::MjcfPartConfig c;
  c.file = file;
  c.depth = 5e-3;        // m
  c.hole_radius = 2e-3;  // m
  try {
    const smp::geometry::PartGeometry g = smp::sim::make_mjcf_part_geometry(c);
    if (g.plug.empty() || g.fixture.empty()) __builtin_trap();  // a part of nothing
  } catch (const std::invalid_argument&) {
    // refused with a message: fine
  }
  return 0;
}
