// The per-thread mjData pool of a sweep (sim/data_pool.h): data given back dirty and taken again
// steps the model bit for bit as newly allocated data does; a model of other sizes gets its own.
#include "smp/sim/data_pool.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <string>
#include <vector>

#include "smp/sim/mjcf.h"
#include "smp/sim/world_file.h"

namespace smp::sim {
namespace {

MjModelPtr model_of(const std::string& file) {
  const WorldLoad w = load_world_file(std::string(SMP_SOURCE_DIR) + "/worlds/" + file);
  EXPECT_TRUE(w.world) << w.diagnostics.text();
  const WorldConfig c = w.world ? *w.world : WorldConfig{};
  return compile_mjcf(make_mjcf(c, make_layout(c)));
}

// The state after `steps` physics steps from d's reset state, a push on every body so that
// contacts and the solver's warm start are exercised: qpos, qvel, qacc_warmstart as bytes.
std::vector<double> stepped(const mjModel* m, mjData* d, int steps) {
  for (int i = 0; i < steps; ++i) {
    for (int b = 1; b < m->nbody; ++b) d->xfrc_applied[6 * b + 2] = -5.0;  // N, down
    mj_step(m, d);
  }
  std::vector<double> s(d->qpos, d->qpos + m->nq);
  s.insert(s.end(), d->qvel, d->qvel + m->nv);
  s.insert(s.end(), d->qacc_warmstart, d->qacc_warmstart + m->nv);
  s.push_back(d->time);
  return s;
}

TEST(DataPool, DataGivenBackDirtyStepsAsNewDataDoes) {
  const MjModelPtr m = model_of("dconnector_9pin_fast.yaml");
  MjDataPtr fresh = make_data(m.get());
  const std::vector<double> expected = stepped(m.get(), fresh.get(), 400);
  give_back(std::move(fresh), m.get());  // dirty: stepped, in contact
  const std::size_t reuses = pooled_data_reuses();
  MjDataPtr reused = pooled_data(m.get());
  EXPECT_EQ(pooled_data_reuses(), reuses + 1);
  const std::vector<double> got = stepped(m.get(), reused.get(), 400);
  ASSERT_EQ(got.size(), expected.size());
  EXPECT_EQ(std::memcmp(got.data(), expected.data(), got.size() * sizeof(double)), 0);
  give_back(std::move(reused), m.get());
}

TEST(DataPool, AModelOfOtherSizesGetsItsOwnData) {
  const MjModelPtr dsub = model_of("dconnector_9pin_fast.yaml");
  const MjModelPtr peg = model_of("peg_in_hole.yaml");
  ASSERT_NE(dsub->ngeom, peg->ngeom);  // (other sizes)
  give_back(pooled_data(dsub.get()), dsub.get());
  const std::size_t reuses = pooled_data_reuses();
  MjDataPtr d = pooled_data(peg.get());  // the D-sub's kept data does not fit
  EXPECT_EQ(pooled_data_reuses(), reuses);
  EXPECT_EQ(d->nbuffer, make_data(peg.get())->nbuffer);
  MjDataPtr again = pooled_data(dsub.get());  // still kept for the D-sub
  EXPECT_EQ(pooled_data_reuses(), reuses + 1);
}

}  // namespace
}  // namespace smp::sim
