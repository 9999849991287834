// smp: the command-line tool: `smp run` (a skill in the simulated cell), `smp sweep` (many
// trials of one, with sampled parameters; `smp sweep rerun` one of them again), `smp tune` (a
// skill's parameters searched), `smp replay` (a run's cycle again on its recorded sensing),
// `smp validate` (skill, world, sweep, tune files), `smp plot` (the paper's figures from a
// trace), `smp draw` (a world's part and fixture), `smp graph` (a skill's state machine),
// `smp render` (a run's video from its trace), `smp describe` (the primitive reference).
#include <CLI/CLI.hpp>

#include "cli_support.h"
#include "describe.h"
#include "draw.h"
#include "identify.h"
#include "graph.h"
#include "plot.h"
#include "render.h"
#include "replay.h"
#include "run.h"
#include "smp/files/write_file.h"
#include "sweep.h"
#include "sweep_compare.h"
#include "sweep_merge.h"
#include "sweep_rerun.h"
#include "tune.h"
#include "validate.h"
#ifdef SMP_WITH_UR
#include "ursim.h"
#endif

int main(int argc, char** argv) {
  CLI::App app{"smp: sensorimotor primitives for force-sensing robot assembly"};
  app.require_subcommand(1);

  std::vector<std::string> types;
  bool markdown = false;
  CLI::App* describe = app.add_subcommand("describe", "list primitive types, their parameters and events");
  describe->add_option("type", types, "primitive types to describe (default: all)");
  describe->add_flag("--markdown", markdown, "print Markdown (docs/primitives.md)");
  bool world_markdown = false, sweep_markdown = false, tune_markdown = false;
  describe->add_flag("--world-markdown", world_markdown,
                     "print the world file reference (docs/world-files.md)");
  describe->add_flag("--sweep-markdown", sweep_markdown,
                     "print the sweep file reference (docs/sweeps.md)");
  describe->add_flag("--tune-markdown", tune_markdown,
                     "print the tune file reference (docs/tuning.md)");

  std::vector<std::string> files, sets;
  CLI::App* validate = app.add_subcommand(
      "validate", "check skill, world, sweep and tune files; errors as FILE:LINE:COLUMN");
  validate
      ->add_option("files", files,
                   "skill, world, sweep or tune files (told apart by their top-level key)")
      ->required();
  validate->add_option(
      "--set", sets,
      "override a skill parameter (name=value) or a world field (section.field=value)");

  smp::cli::RunArgs run_args;
  CLI::App* run = smp::cli::add_run(app, run_args);

  smp::cli::SweepArgs sweep_args;
  CLI::App* sweep = smp::cli::add_sweep(app, sweep_args);
  smp::cli::SweepRerunArgs sweep_rerun_args;
  CLI::App* sweep_rerun = smp::cli::add_sweep_rerun(*sweep, sweep_rerun_args);
  smp::cli::SweepMergeArgs sweep_merge_args;
  CLI::App* sweep_merge = smp::cli::add_sweep_merge(*sweep, sweep_merge_args);
  smp::cli::SweepCompareArgs sweep_compare_args;
  CLI::App* sweep_compare = smp::cli::add_sweep_compare(*sweep, sweep_compare_args);

  smp::cli::TuneArgs tune_args;
  CLI::App* tune = smp::cli::add_tune(app, tune_args);

#ifdef SMP_WITH_UR
  smp::cli::UrsimArgs ursim_args;
  CLI::App* ursim = smp::cli::add_ursim(app, ursim_args);
#endif

  smp::cli::ReplayArgs replay_args;
  CLI::App* replay = smp::cli::add_replay(app, replay_args);

  smp::cli::PlotArgs plot_args;
  CLI::App* plot = smp::cli::add_plot(app, plot_args);

  smp::cli::IdentifyArgs identify_args;
  CLI::App* identify = smp::cli::add_identify(app, identify_args);

  smp::cli::DrawArgs draw_args;
  CLI::App* draw = smp::cli::add_draw(app, draw_args);

  smp::cli::GraphArgs graph_args;
  CLI::App* graph = smp::cli::add_graph(app, graph_args);

  smp::cli::RenderArgs render_args;
  CLI::App* render = smp::cli::add_render(app, render_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (describe->parsed() && world_markdown) return smp::cli::describe_world_markdown();
  if (describe->parsed() && sweep_markdown) return smp::cli::describe_sweep_markdown();
  if (describe->parsed() && tune_markdown) return smp::cli::describe_tune_markdown();
  if (describe->parsed()) return smp::cli::describe(types, markdown);
  if (plot->parsed()) return smp::cli::plot(plot_args);
  // A command's unexpected error (not a bad file: those are exit 2 with their place) is one line.
  const auto guarded = [](const char* name, auto&& command) {
    try {
      return command();
    } catch (const smp::files::WriteError& e) {  // an output not written: its own exit code
      smp::cli::print_error(name, e.what());
      return smp::cli::kExitWriteFailed;
    } catch (const std::filesystem::filesystem_error& e) {  // the output folder
      smp::cli::print_error(name, e.what());
      return smp::cli::kExitWriteFailed;
    } catch (const std::exception& e) {
      smp::cli::print_error(name, e.what());
      return smp::cli::kExitBadInput;
    }
  };
  if (run->parsed()) return guarded("run", [&] { return smp::cli::run(run_args); });
  if (replay->parsed()) return guarded("replay", [&] { return smp::cli::replay(replay_args); });
#ifdef SMP_WITH_UR
  if (ursim->parsed()) return guarded("ursim", [&] { return smp::cli::ursim(ursim_args); });
#endif
  if (render->parsed()) return guarded("render", [&] { return smp::cli::render(render_args); });
  if (sweep_rerun->parsed())
    return guarded("sweep rerun", [&] { return smp::cli::sweep_rerun(sweep_rerun_args); });
  if (sweep_merge->parsed())
    return guarded("sweep merge", [&] { return smp::cli::sweep_merge(sweep_merge_args); });
  if (sweep_compare->parsed())
    return guarded("sweep compare", [&] { return smp::cli::sweep_compare(sweep_compare_args); });
  if (sweep->parsed()) return guarded("sweep", [&] { return smp::cli::sweep(sweep_args); });
  if (tune->parsed()) return guarded("tune", [&] { return smp::cli::tune(tune_args); });
  if (validate->parsed()) return smp::cli::validate(files, sets);
  if (identify->parsed())
    return guarded("identify", [&] { return smp::cli::identify(identify_args); });
  if (draw->parsed()) return guarded("draw", [&] { return smp::cli::draw(draw_args); });
  if (graph->parsed()) return guarded("graph", [&] { return smp::cli::graph(graph_args); });
  return 2;
}
