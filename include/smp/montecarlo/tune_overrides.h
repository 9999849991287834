#pragma once
// What `smp tune` and smp.tune do to a loaded tune file before it runs (docs/tuning.md): the
// --trials, --evaluations and --held-out numbers that replace the file's, refused when they
// leave no generation or make the training seeds overlap the held-out ones; the check that the
// first training trial loads; the command that resumes the tune. Setup-time code.
#include <optional>
#include <string>

#include "smp/diagnostics/diagnostics.h"
#include "smp/montecarlo/tune_file.h"

namespace smp::montecarlo {

inline constexpr long long kMaxTuneEvaluations = 1'000'000;  // --evaluations at most

// Each one, when given, replaces the file's number.
struct TuneOverrides {
  std::optional<long long> trials;       // training trials per evaluation, 1..kMaxTrials
  std::optional<long long> evaluations;  // the budget's evaluations, 1..kMaxTuneEvaluations
  std::optional<long long> held_out;     // held-out trials, 1..kMaxTrials
};

// Applies `o` to `tune`; nothing, or the refusal's text (naming the CLI's options, "--evaluations
// 6 is fewer than ..."), `tune` then partly changed: a number out of its range, evaluations
// fewer than the population + 1, or training seeds that overlap the held-out seeds.
std::optional<std::string> apply_tune_overrides(TuneDefinition& tune, const TuneOverrides& o);

// The first training trial with the skill's own values: its load error, if it has one (checked
// before anything is written).
std::optional<Diagnostic> first_training_trial_error(const TuneDefinition& tune);

// "smp tune FILE --resume OUT [--trials N] [--evaluations N] [--held-out N]": what
// checkpoint.json and a stopped tune tell the user to run.
std::string tune_resume_command(const std::string& file, const std::string& out,
                                const TuneOverrides& o);

// Where a tune writes: `out`, else the `resume` folder, else default_out_folder(tune's name).
std::string tune_out_folder(const TuneDefinition& tune, const std::string& out,
                            const std::string& resume);

}  // namespace smp::montecarlo
