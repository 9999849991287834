// montecarlo::choose_shard: `--shard K/N`, a Slurm job array's task, a Kubernetes Indexed Job's
// pod, and what is refused, each with its whole message (the CLI prints it as it is).
#include "smp/montecarlo/shard_choice.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace smp::montecarlo {
namespace {

// An environment of the given variables only.
Environment environment_of(std::map<std::string, std::string> variables) {
  return [variables = std::move(variables)](const char* name) -> const char* {
    const auto at = variables.find(name);
    return at == variables.end() ? nullptr : at->second.c_str();
  };
}

const Environment kNoVariables = environment_of({});

TEST(ShardChoice, KOfNIsTheShardWithIndexKMinusOne) {
  const ShardChoice c = choose_shard("2/4", 10, kNoVariables);
  ASSERT_TRUE(c.shard) << c.error;
  EXPECT_EQ(c.shard->index, 1u);
  EXPECT_EQ(c.shard->count, 4u);
  EXPECT_EQ(c.source, "--shard 2/4");
  EXPECT_EQ(shard_name(*c.shard), "2/4");
  EXPECT_EQ(shard_trials_text(*c.shard, 10), "1, 5, 9");
  EXPECT_EQ(shard_trials_text(*c.shard, 20), "1, 5, ..., 17");
}

TEST(ShardChoice, RefusesWhatIsNotKOfNAndAShardWithoutTrials) {
  for (const char* text : {"0/3", "4/3", "3", "a/3", "1/", "-1/3", "1/3x", ""}) {
    const ShardChoice c = choose_shard(text, 6, kNoVariables);
    EXPECT_FALSE(c.shard) << text;
    EXPECT_EQ(c.error, std::string("--shard: '") + text +
                           "' is not K/N with 1 <= K <= N (e.g. 2/4), slurm or k8s");
  }
  const ShardChoice empty = choose_shard("7/7", 6, kNoVariables);
  EXPECT_FALSE(empty.shard);
  EXPECT_EQ(empty.error, "--shard 7/7 holds no trial: the sweep has 6 trials, at most 6 shards");
}

TEST(ShardChoice, ASlurmTasksPlaceInItsArrayIsItsShard) {
  // --array=1-4: task 3 is the third of four.
  const ShardChoice c = choose_shard("slurm", 10,
                                     environment_of({{"SLURM_ARRAY_TASK_ID", "3"},
                                                     {"SLURM_ARRAY_TASK_MIN", "1"},
                                                     {"SLURM_ARRAY_TASK_COUNT", "4"}}));
  ASSERT_TRUE(c.shard) << c.error;
  EXPECT_EQ(c.shard->index, 2u);
  EXPECT_EQ(c.shard->count, 4u);
  EXPECT_EQ(c.source, "Slurm array task 3 (3 of 4)");
  // --array=0-6:2: task 4 is the third of four.
  const ShardChoice stepped = choose_shard("slurm", 10,
                                           environment_of({{"SLURM_ARRAY_TASK_ID", "4"},
                                                           {"SLURM_ARRAY_TASK_MIN", "0"},
                                                           {"SLURM_ARRAY_TASK_STEP", "2"},
                                                           {"SLURM_ARRAY_TASK_COUNT", "4"}}));
  ASSERT_TRUE(stepped.shard) << stepped.error;
  EXPECT_EQ(stepped.shard->index, 2u);
}

TEST(ShardChoice, RefusesASlurmTaskOutsideItsArrayOrWithoutItsVariables) {
  EXPECT_EQ(choose_shard("slurm", 6, kNoVariables).error,
            "--shard slurm: SLURM_ARRAY_TASK_ID is not set (not a task of a Slurm job array: "
            "submit with sbatch --array=0-<N-1>)");
  const ShardChoice outside = choose_shard("slurm", 6,
                                           environment_of({{"SLURM_ARRAY_TASK_ID", "5"},
                                                           {"SLURM_ARRAY_TASK_MIN", "1"},
                                                           {"SLURM_ARRAY_TASK_COUNT", "3"}}));
  EXPECT_FALSE(outside.shard);
  EXPECT_EQ(outside.error,
            "--shard slurm: array task 5 is not one of 3 tasks from 1 in steps of 1: give the "
            "array as one range, sbatch --array=0-<N-1>");
}

TEST(ShardChoice, AKubernetesPodsCompletionIndexIsItsShard) {
  const ShardChoice c = choose_shard(
      "k8s", 6, environment_of({{"JOB_COMPLETION_INDEX", "0"}, {"SMP_SHARD_COUNT", "3"}}));
  ASSERT_TRUE(c.shard) << c.error;
  EXPECT_EQ(c.shard->index, 0u);
  EXPECT_EQ(c.shard->count, 3u);
  EXPECT_EQ(c.source, "Kubernetes completion index 0 (1 of 3)");
  EXPECT_EQ(choose_shard("k8s", 6,
                         environment_of({{"JOB_COMPLETION_INDEX", "4"}, {"SMP_SHARD_COUNT", "4"}}))
                .error,
            "--shard k8s: JOB_COMPLETION_INDEX=4 is not below SMP_SHARD_COUNT=4 (set it to the "
            "Job's completions)");
  EXPECT_EQ(choose_shard("k8s", 6,
                         environment_of({{"JOB_COMPLETION_INDEX", "x"}, {"SMP_SHARD_COUNT", "4"}}))
                .error,
            "--shard k8s: JOB_COMPLETION_INDEX='x' is not a whole number");
  EXPECT_EQ(choose_shard("k8s", 6, environment_of({{"JOB_COMPLETION_INDEX", "1"}})).error,
            "--shard k8s: SMP_SHARD_COUNT is not set (not a pod of a Kubernetes Indexed Job)");
}

}  // namespace
}  // namespace smp::montecarlo
