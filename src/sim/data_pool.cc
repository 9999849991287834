#include "smp/sim/data_pool.h"

#include <mujoco/mujoco.h>

#include <cstddef>
#include <cstring>
#include <utility>
#include <vector>

namespace smp::sim {
namespace {

// mjModel's size fields: every int from nq up to the options (MuJoCo 2.2's mjmodel.h). Two
// models with the same bytes here lay their mjData out the same.
constexpr std::size_t kSizesBytes = offsetof(mjModel, opt);

struct KeptData {
  std::vector<unsigned char> sizes;  // the model's size fields, as bytes
  MjDataPtr data;
};

constexpr std::size_t kMaxKept = 2;  // a worker runs one trial at a time; a test may hold two

struct ThreadPool {
  std::vector<KeptData> kept;
  std::size_t reuses = 0;
};
thread_local ThreadPool pool;

std::vector<unsigned char> sizes_of(const mjModel* m) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(m);
  return {bytes, bytes + kSizesBytes};
}

}  // namespace

MjDataPtr pooled_data(const mjModel* m) {
  const std::vector<unsigned char> sizes = sizes_of(m);
  for (auto it = pool.kept.begin(); it != pool.kept.end(); ++it) {
    if (it->sizes != sizes) continue;
    MjDataPtr d = std::move(it->data);
    pool.kept.erase(it);
    mj_resetData(m, d.get());
    ++pool.reuses;
    return d;
  }
  return make_data(m);
}

void give_back(MjDataPtr d, const mjModel* m) noexcept {
  if (!d) return;
  try {
    if (pool.kept.size() >= kMaxKept) pool.kept.erase(pool.kept.begin());  // the oldest freed
    pool.kept.push_back(KeptData{sizes_of(m), std::move(d)});
  } catch (...) {  // (no memory to keep it: it is freed, as d's owner would)
  }
}

std::size_t pooled_data_reuses() noexcept { return pool.reuses; }

}  // namespace smp::sim
