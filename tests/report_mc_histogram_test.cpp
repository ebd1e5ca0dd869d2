// The histograms of `crashfit mc --out` (report/mc_histogram.h): one per EDR, quantity and corridor,
// each saying what it shows, with the best estimate and both percentiles marked.
#include "report/mc_histogram.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/support/defaults.h"
#include "tests/support/iptm.h"
#include "tests/support/mc_study.h"

namespace crashfit::report {
namespace report_mc_histogram_test {

TEST(McHistogram, DefaultsAreTheDocumentedOnes) {
  const HistogramSvgDef in_class{}, from_function = histogram_svg_defaults();
  test::expect_default(in_class.width_px, from_function.width_px, 760.0, "width_px");
  test::expect_default(in_class.height_px, from_function.height_px, 440.0, "height_px");
  test::expect_default(in_class.bins, from_function.bins, 50, "bins");
}

TEST(McHistogram, Pictures) {
  const uncertainty::McResult r = uncertainty::run_monte_carlo(test::iptm_scenario(), test::two_corridor_study(4000));
  const auto pictures = mc_histograms(r, units::DisplaySystem::US, histogram_svg_defaults());
  EXPECT_EQ(pictures.size(), 48u);  // 4 EDRs x 6 quantities x 2 corridors
  EXPECT_EQ(pictures[0].first, "mc_chevy_A_dv_cg_x_corridor-none.svg");
  const std::string& svg = pictures[0].second;
  for (const char* part : {"<svg", "EDR A (chevy), corridor none: Δv at the CG, x component", "in mph", "Δv_x (mph)",
                           "trials per bin", "best estimate 1.624 mph", "2.5 % and 97.5 % percentiles", "</svg>"}) {
    EXPECT_NE(svg.find(part), std::string::npos) << part;
  }
  std::size_t dashed = 0;
  for (std::size_t p = svg.find("stroke-dasharray"); p != std::string::npos; p = svg.find("stroke-dasharray", p + 1))
    ++dashed;
  EXPECT_EQ(dashed, 2u);
}

}  // namespace report_mc_histogram_test
}  // namespace crashfit::report
