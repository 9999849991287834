#include "smp/report/response_figure.h"

#include <fmt/format.h>

#include <iterator>
#include <stdexcept>

#include "smp/files/write_file.h"
#include "smp/report/gnuplot.h"

namespace smp::report {
namespace {

namespace fs = std::filesystem;

std::string panel_data(const ResponsePanel& p) {
  if (p.commanded.size() != p.t.size() || p.measured.size() != p.t.size() ||
      p.model.size() != p.t.size())
    throw std::runtime_error("response figure: panel '" + p.title +
                             "' has series of other lengths");
  std::string out;
  auto it = std::back_inserter(out);
  for (std::size_t k = 0; k < p.t.size(); ++k)
    fmt::format_to(it, "{} {} {} {}\n", p.t[k], p.commanded[k], p.measured[k], p.model[k]);
  return out;
}

}  // namespace

void draw_responses(const std::vector<ResponsePanel>& panels, const std::string& title,
                    const std::string& model, const fs::path& png, const std::string& gnuplot) {
  const gnuplot::WorkFolder folder;
  const fs::path& work = folder.path();
  const gnuplot::Terminal terminal = gnuplot::find_terminal(gnuplot);
  const fs::path target = fs::absolute(png);
  const int rows = static_cast<int>((panels.size() + 1) / 2);
  std::string s;
  auto it = std::back_inserter(s);
  fmt::format_to(
      it,
      "set terminal {} size 1400,{} font ',10'\nset termoption noenhanced\n"
      "set output {}\nset multiplot layout {},2 title {}\n"
      "set grid lc rgb '#e0e0e0'\nset key below horizontal font ',9'\nset xlabel 't (s)'\n",
      terminal.name, 120 + 330 * rows, gnuplot::quoted(target.string()), rows,
      gnuplot::quoted(title));
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const std::string data = fmt::format("panel_{}.dat", i);
    files::write_file_atomically((work / data).string(), panel_data(panels[i]));
    fmt::format_to(it,
                   "set title {}\nplot '{}' using 1:2 with lines lw 1 lc rgb '#a0a0a0' title "
                   "'commanded', \\\n"
                   "     '' using 1:3 with lines lw 1.6 lc rgb '#1f77b4' title 'robot, measured', "
                   "\\\n     '' using 1:4 with lines lw 1.2 dt 2 lc rgb '#d62728' title {}\n",
                   gnuplot::quoted(panels[i].title), data, gnuplot::quoted(model));
  }
  fmt::format_to(it, "unset multiplot\n");
  files::write_file_atomically((work / "response.gp").string(), s);
  gnuplot::draw(gnuplot, work, work / "response.gp", target);
}

}  // namespace smp::report
