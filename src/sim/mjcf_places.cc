#include "mjcf_places.h"

#include <fmt/format.h>

#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

#include "mjcf_tags.h"
#include "smp/files/read_file.h"
#include "smp/sim/mjcf_part.h"

namespace smp::sim {
namespace {

struct GeomPlace {
  std::string place;  // FILE:LINE:COLUMN
  std::string name;   // its name attribute, "" without one
};

// The bodies and geoms of an MJCF text with its includes spliced in, as MuJoCo 2.2 compiles
// them: bodies in depth-first order from the world body (id 0), each body's own geoms in the
// order written.
class BodyWalk {
 public:
  explicit BodyWalk(const std::string& file) {
    const std::string dir = std::filesystem::path(file).parent_path().string();
    model_dir_ = dir.empty() ? "" : dir + "/";  // an include is read from the model's folder
    geoms_.emplace_back();                      // the world body's
    read(file, false);
  }
  bool ok() const { return ok_; }
  const std::vector<std::vector<GeomPlace>>& geoms() const { return geoms_; }

 private:
  void read(const std::string& path, bool included) {
    std::string text;
    try {
      text = files::read_regular_file(path, kMaxMjcfPartBytes, "an MJCF file");
    } catch (const files::ReadError&) {
      ok_ = false;
      return;
    }
    int depth = 0;  // of elements open in this file
    for (const MjcfTag& t : mjcf_tags(text)) {
      if (!ok_ || ++tags_ > kMaxTags) {
        ok_ = false;
        return;
      }
      if (t.closing) {
        if (--depth < 0) {  // malformed: MuJoCo says so
          ok_ = false;
          return;
        }
        if (included && depth == 0) return;  // the included file's root: not spliced
        if (stack_.empty() || stack_.back().name != t.name) {
          ok_ = false;
          return;
        }
        if (stack_.back().body) bodies_.pop_back();
        stack_.pop_back();
        if (depth == 0) return;  // what follows the root element, MuJoCo does not read
        continue;
      }
      const bool root = included && depth == 0;
      if (!t.empty) ++depth;
      if (root) {
        if (t.empty) return;  // <mujoco/>: nothing to splice
        continue;
      }
      const std::string parent = stack_.empty() ? "" : stack_.back().name;
      const bool in_body = parent == "body" || parent == "worldbody";
      if (t.name == "include" && t.values.count("file") && ++includes_ <= kMaxIncludes)
        read(model_dir_ + t.values.at("file"), true);
      if (t.name == "geom" && in_body) {
        const std::string name = t.values.count("name") ? t.values.at("name") : "";
        geoms_[body()].push_back(
            {fmt::format("{}:{}", path, mjcf_line_column(text, t.offset)), name});
      }
      if (t.empty) continue;
      const bool body = t.name == "body" && in_body;  // (a <body> elsewhere is no body)
      if (body) {
        bodies_.push_back(static_cast<int>(geoms_.size()));
        geoms_.emplace_back();
      }
      stack_.push_back({t.name, body});
    }
  }
  int body() const { return bodies_.empty() ? 0 : bodies_.back(); }

  static constexpr std::size_t kMaxTags = 4'000'000;  // a 16 MiB text has fewer
  static constexpr int kMaxIncludes = 1000;           // (MuJoCo refuses a repeated include)
  std::string model_dir_;
  struct Open {
    std::string name;
    bool body = false;  // it opened a body (bodies_'s last)
  };
  std::vector<Open> stack_;                    // the open elements
  std::vector<int> bodies_;                    // ids of the open bodies
  std::vector<std::vector<GeomPlace>> geoms_;  // by body id
  std::size_t tags_ = 0;
  int includes_ = 0;
  bool ok_ = true;
};

}  // namespace

std::string mjcf_geom_place(const std::string& file, const mjModel* m, int geom) {
  const BodyWalk walk(file);
  const auto& geoms = walk.geoms();
  if (!walk.ok() || static_cast<int>(geoms.size()) != m->nbody) return file;
  for (int b = 0; b < m->nbody; ++b) {
    if (static_cast<int>(geoms[b].size()) != m->body_geomnum[b]) return file;
    for (int k = 0; k < m->body_geomnum[b]; ++k) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, m->body_geomadr[b] + k);
      if (geoms[b][k].name != (name != nullptr ? name : "")) return file;
    }
  }
  const int b = m->geom_bodyid[geom];
  return geoms[b][geom - m->body_geomadr[b]].place;
}

}  // namespace smp::sim
