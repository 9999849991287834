// The servo response figure (smp identify's identify.png): drawn for its panels, refused for a
// panel whose series differ in length, with no file left behind.
#include "smp/report/response_figure.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "smp/report/gnuplot.h"

namespace smp::report {
namespace {

namespace fs = std::filesystem;

ResponsePanel step_panel(const std::string& title) {
  ResponsePanel p;
  p.title = title;
  for (int k = 0; k < 300; ++k) {
    const double t = 1e-3 * k, u = k >= 50 ? 10.0 : 0.0;  // s, mm/s
    p.t.push_back(t);
    p.commanded.push_back(u);
    p.measured.push_back(k >= 50 ? 10.0 * (1.0 - std::exp(-(t - 0.05) / 0.01)) : 0.0);
    p.model.push_back(k >= 52 ? 10.0 * (1.0 - std::exp(-(t - 0.052) / 0.01)) : 0.0);
  }
  return p;
}

TEST(ResponseFigure, DrawsEveryPanelAndRefusesSeriesOfOtherLengths) {
  ASSERT_EQ(std::system("gnuplot --version > /dev/null 2>&1"), 0)
      << "gnuplot is not installed: it is a project dependency (Debian: gnuplot-nox)";
  const fs::path png =
      fs::temp_directory_path() / fmt::format("smp_response_test_{}.png", ::getpid());
  fs::remove(png);
  draw_responses({step_panel("x (mm/s)"), step_panel("y (mm/s)"), step_panel("z (mm/s)")}, "a step",
                 "a cell 2 ms later", png);
  ASSERT_TRUE(fs::exists(png));
  EXPECT_GT(fs::file_size(png), 10000u);  // bytes: three panels of lines, not an empty canvas
  fs::remove(png);

  ResponsePanel cut = step_panel("x (mm/s)");
  cut.model.pop_back();
  EXPECT_THROW(draw_responses({cut}, "cut", "cell", png), std::runtime_error);
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
}  // namespace smp::report
