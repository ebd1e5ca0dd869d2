// The posterior's report text (report/src/posterior_report.cpp): the sampler's line names each
// move with its share and its source, the stretch move's share being what the others leave, and
// says where the sampling phase's KDE kernels came from.
#include "report/posterior_report.h"

#include <gtest/gtest.h>

#include <string>

namespace crashfit::report {
namespace report_posterior_report_test {

inference::EventPosterior run_with(double kde, double jumps, std::size_t kernels) {
  inference::EventPosterior r;
  r.part.names = {"a", "b"};
  r.part.walkers = 8;
  r.part.sampling_walkers = 8;
  r.part.ensembles = 4;
  r.part.warmup_steps = 20;
  r.part.kde_fraction = kde;
  r.part.mode_jump_fraction = jumps;
  r.part.runs.resize(4);
  for (auto& e : r.part.runs) {
    e.stored_steps = 40;
    e.kernels.assign(kernels * 2, 0.5);
  }
  return r;
}

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }

TEST(PosteriorReport, TheSamplerLineNamesEachMoveWithItsShare) {
  const std::string kde_only = sampler_line(run_with(1.0, 0.0, 80));
  EXPECT_TRUE(has(kde_only, "1.00 KDE independence moves (emcee 3; in the sampling phase from 80 warm-up states per ensemble"))
      << kde_only;
  EXPECT_FALSE(has(kde_only, "stretch")) << kde_only;
  EXPECT_FALSE(has(kde_only, "mode jumps")) << kde_only;
  EXPECT_TRUE(has(kde_only, "4 ensembles of 8 walkers, 20 warm-up and 40 stored steps")) << kde_only;

  const std::string mixed = sampler_line(run_with(0.5, 0.1, 0));
  EXPECT_TRUE(has(mixed, "0.50 KDE independence moves (emcee 3)")) << mixed;
  EXPECT_TRUE(has(mixed, "0.10 DE-MCMC mode jumps (ter Braak 2006)")) << mixed;
  EXPECT_TRUE(has(mixed, "0.40 stretch moves (Goodman & Weare 2010)")) << mixed;

  const std::string stretch = sampler_line(run_with(0.0, 0.0, 0));
  EXPECT_TRUE(has(stretch, "Ensemble sampler (1.00 stretch moves (Goodman & Weare 2010))")) << stretch;
}

}  // namespace report_posterior_report_test
}  // namespace crashfit::report
