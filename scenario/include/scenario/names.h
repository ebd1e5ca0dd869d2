#pragma once
// The spelling of every choice a scenario file names by a word (docs/scenario-format.md), written
// once: the readers (scenario/src/) accept these words and list them in these orders in their
// messages, and the reports print them. Each name(e) is an exhaustive switch (names.cpp), so a new
// enumerator does not compile (-Wswitch) until it has its word; each kXxx array is every enumerator
// in the enumeration's order (tests/scenario_names_test.cpp checks both).
// The file's words for the NLopt algorithms are the library's names, except "MLSL" (G_MLSL_LDS).
#include <array>
#include <optional>
#include <string_view>

#include "scenario/choices.h"
#include "scenario/evidence.h"
#include "scenario/fit.h"
#include "scenario/impact.h"
#include "scenario/uncertainty.h"

namespace crashfit::scenario {

std::string_view name(WheelMode e);
inline constexpr std::array kWheelModes{WheelMode::FreeRolling, WheelMode::Braked, WheelMode::Locked, WheelMode::Gone};
std::string_view name(TireModel e);
inline constexpr std::array kTireModels{TireModel::LinearSaturating, TireModel::Brush};
std::string_view name(ImpactModel e);
inline constexpr std::array kImpactModels{ImpactModel::FullImpact, ImpactModel::GivenRatio, ImpactModel::Isotropic};
std::string_view name(CrushPoint e);
inline constexpr std::array kCrushPoints{CrushPoint::MaxCrush, CrushPoint::Centroid};
std::string_view name(EdrAxes e);
inline constexpr std::array kEdrAxes{EdrAxes::Vehicle, EdrAxes::Module};
std::string_view name(DistributionKind e);
inline constexpr std::array kDistributionKinds{DistributionKind::Uniform, DistributionKind::Normal,
                                               DistributionKind::Triangular};
std::string_view name(FixedObjectKind e);
inline constexpr std::array kFixedObjectKinds{FixedObjectKind::Wall, FixedObjectKind::Pole, FixedObjectKind::Polygon};
std::string_view name(AccelFrame e);
inline constexpr std::array kAccelFrames{AccelFrame::Local, AccelFrame::Global};
std::string_view name(Side e);
inline constexpr std::array kSides{Side::Front, Side::Rear, Side::Left, Side::Right};
std::string_view name(CorridorModel e);
inline constexpr std::array kCorridorModels{CorridorModel::None, CorridorModel::Paper, CorridorModel::Custom};
std::string_view name(CorridorComponents e);
inline constexpr std::array kCorridorComponents{CorridorComponents::Both, CorridorComponents::Longitudinal};
std::string_view name(FitParameterKind e);
inline constexpr std::array kFitParameterKinds{
    FitParameterKind::Speed,       FitParameterKind::Heading,      FitParameterKind::ImpactOffset,
    FitParameterKind::ContactAngle, FitParameterKind::Restitution, FitParameterKind::Friction,
    FitParameterKind::RoadFriction, FitParameterKind::Brake,       FitParameterKind::Steer,
    FitParameterKind::YawInertia};
std::string_view name(FitTargetKind e);
inline constexpr std::array kFitTargetKinds{FitTargetKind::Rest,   FitTargetKind::PathPoint, FitTargetKind::ImpactPoint,
                                            FitTargetKind::Dv,     FitTargetKind::Domega,    FitTargetKind::Bound,
                                            FitTargetKind::Speed,  FitTargetKind::EdrDv};
std::string_view name(FitBoundQuantity e);
inline constexpr std::array kFitBoundQuantities{FitBoundQuantity::ImpactSpeed, FitBoundQuantity::Dv,
                                                FitBoundQuantity::Domega, FitBoundQuantity::TimeToRest,
                                                FitBoundQuantity::PathLength};
std::string_view name(FitGlobalAlgorithm e);
inline constexpr std::array kFitGlobalAlgorithms{FitGlobalAlgorithm::DirectL, FitGlobalAlgorithm::Crs2Lm,
                                                 FitGlobalAlgorithm::Mlsl, FitGlobalAlgorithm::None};
std::string_view name(FitLocalAlgorithm e);
inline constexpr std::array kFitLocalAlgorithms{FitLocalAlgorithm::Bobyqa, FitLocalAlgorithm::Sbplx};
std::string_view name(FitProfileMode e);
inline constexpr std::array kFitProfileModes{FitProfileMode::Reoptimize, FitProfileMode::Fixed, FitProfileMode::None};

// The enumerator of `all` spelled `word`, or nullopt (for formats other than the scenario file
// that use the same words, such as a Monte Carlo shard file).
template <class E, std::size_t N>
std::optional<E> parse_name(std::string_view word, const std::array<E, N>& all) {
  for (E e : all) {
    if (name(e) == word) return e;
  }
  return std::nullopt;
}

}  // namespace crashfit::scenario
