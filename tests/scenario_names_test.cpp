// The spelling of each choice (scenario/src/names.cpp): for every enumeration, its array lists each
// enumerator once in the enumeration's order, every enumerator has a non-blank word of its own,
// and parse_name() turns each word back into its enumerator and refuses any other word.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <set>
#include <string>
#include <string_view>

#include "scenario/names.h"

namespace crashfit::scenario {
namespace scenario_names_test {

template <class E, std::size_t N>
void expect_table(const std::array<E, N>& all, const char* what) {
  std::set<std::string_view> words;
  for (std::size_t i = 0; i < N; ++i) {
    EXPECT_EQ(static_cast<std::size_t>(all[i]), i) << what << ": the array is not in the enumeration's order";
    const std::string_view w = name(all[i]);
    EXPECT_FALSE(w.empty()) << what << " " << i;
    EXPECT_EQ(w.find_first_of(" \t\""), std::string_view::npos) << what << ": " << w;
    EXPECT_TRUE(words.insert(w).second) << what << ": \"" << w << "\" twice";
    EXPECT_EQ(parse_name(w, all), all[i]) << what << ": " << w;
  }
  EXPECT_EQ(parse_name("no such word", all), std::nullopt) << what;
  EXPECT_EQ(parse_name("", all), std::nullopt) << what;
}

TEST(Names, EveryTableIsCompleteOrderedAndRoundTrips) {
  expect_table(kWheelModes, "WheelMode");
  expect_table(kTireModels, "TireModel");
  expect_table(kImpactModels, "ImpactModel");
  expect_table(kCrushPoints, "CrushPoint");
  expect_table(kEdrAxes, "EdrAxes");
  expect_table(kDistributionKinds, "DistributionKind");
  expect_table(kFixedObjectKinds, "FixedObjectKind");
  expect_table(kAccelFrames, "AccelFrame");
  expect_table(kSides, "Side");
  expect_table(kCorridorModels, "CorridorModel");
  expect_table(kCorridorComponents, "CorridorComponents");
  expect_table(kFitParameterKinds, "FitParameterKind");
  expect_table(kFitTargetKinds, "FitTargetKind");
  expect_table(kFitBoundQuantities, "FitBoundQuantity");
  expect_table(kFitGlobalAlgorithms, "FitGlobalAlgorithm");
  expect_table(kFitLocalAlgorithms, "FitLocalAlgorithm");
  expect_table(kFitProfileModes, "FitProfileMode");
}

// The last enumerator of each enumeration is in its array (a new enumerator added at the end and
// left out of the array would make the array one short).
TEST(Names, ArraysEndAtTheLastEnumerator) {
  EXPECT_EQ(kWheelModes.back(), WheelMode::Gone);
  EXPECT_EQ(kTireModels.back(), TireModel::Brush);
  EXPECT_EQ(kImpactModels.back(), ImpactModel::Isotropic);
  EXPECT_EQ(kCrushPoints.back(), CrushPoint::Centroid);
  EXPECT_EQ(kEdrAxes.back(), EdrAxes::Module);
  EXPECT_EQ(kDistributionKinds.back(), DistributionKind::Triangular);
  EXPECT_EQ(kFixedObjectKinds.back(), FixedObjectKind::Polygon);
  EXPECT_EQ(kAccelFrames.back(), AccelFrame::Global);
  EXPECT_EQ(kSides.back(), Side::Right);
  EXPECT_EQ(kCorridorModels.back(), CorridorModel::Custom);
  EXPECT_EQ(kCorridorComponents.back(), CorridorComponents::Longitudinal);
  EXPECT_EQ(kFitParameterKinds.back(), FitParameterKind::YawInertia);
  EXPECT_EQ(kFitTargetKinds.back(), FitTargetKind::EdrDv);
  EXPECT_EQ(kFitBoundQuantities.back(), FitBoundQuantity::PathLength);
  EXPECT_EQ(kFitGlobalAlgorithms.back(), FitGlobalAlgorithm::None);
  EXPECT_EQ(kFitLocalAlgorithms.back(), FitLocalAlgorithm::Sbplx);
  EXPECT_EQ(kFitProfileModes.back(), FitProfileMode::None);
}

// The words are the scenario format's (docs/scenario-format.md): a few that the reports print.
TEST(Names, SpellingsOfTheFormat) {
  EXPECT_EQ(name(WheelMode::FreeRolling), "free");
  EXPECT_EQ(name(TireModel::LinearSaturating), "linear");
  EXPECT_EQ(name(CrushPoint::MaxCrush), "max_crush");
  EXPECT_EQ(name(AccelFrame::Global), "global");
  EXPECT_EQ(name(FitGlobalAlgorithm::Mlsl), "MLSL");
  EXPECT_EQ(side_name(Side::Front), "front");
}

}  // namespace scenario_names_test
}  // namespace crashfit::scenario
