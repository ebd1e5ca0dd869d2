// The spelling of each choice (scenario/names.h).
#include "scenario/names.h"

namespace crashfit::scenario {

std::string_view name(WheelMode e) {
  switch (e) {
    case WheelMode::FreeRolling: return "free";
    case WheelMode::Braked: return "braked";
    case WheelMode::Locked: return "locked";
    case WheelMode::Gone: return "gone";
  }
  return {};
}

std::string_view name(TireModel e) {
  switch (e) {
    case TireModel::LinearSaturating: return "linear";
    case TireModel::Brush: return "brush";
  }
  return {};
}

std::string_view name(ImpactModel e) {
  switch (e) {
    case ImpactModel::FullImpact: return "full";
    case ImpactModel::GivenRatio: return "ratio";
    case ImpactModel::Isotropic: return "isotropic";
  }
  return {};
}

std::string_view name(CrushPoint e) {
  switch (e) {
    case CrushPoint::MaxCrush: return "max_crush";
    case CrushPoint::Centroid: return "centroid";
  }
  return {};
}

std::string_view name(EdrAxes e) {
  switch (e) {
    case EdrAxes::Vehicle: return "vehicle";
    case EdrAxes::Module: return "module";
  }
  return {};
}

std::string_view name(DistributionKind e) {
  switch (e) {
    case DistributionKind::Uniform: return "uniform";
    case DistributionKind::Normal: return "normal";
    case DistributionKind::Triangular: return "triangular";
  }
  return {};
}

std::string_view name(FixedObjectKind e) {
  switch (e) {
    case FixedObjectKind::Wall: return "wall";
    case FixedObjectKind::Pole: return "pole";
    case FixedObjectKind::Polygon: return "polygon";
  }
  return {};
}

std::string_view name(AccelFrame e) {
  switch (e) {
    case AccelFrame::Local: return "local";
    case AccelFrame::Global: return "global";
  }
  return {};
}

std::string_view name(Side e) {
  switch (e) {
    case Side::Front: return "front";
    case Side::Rear: return "rear";
    case Side::Left: return "left";
    case Side::Right: return "right";
  }
  return {};
}

std::string_view name(CorridorModel e) {
  switch (e) {
    case CorridorModel::None: return "none";
    case CorridorModel::Paper: return "paper";
    case CorridorModel::Custom: return "custom";
  }
  return {};
}

std::string_view name(CorridorComponents e) {
  switch (e) {
    case CorridorComponents::Both: return "both";
    case CorridorComponents::Longitudinal: return "longitudinal";
  }
  return {};
}

std::string_view name(FitParameterKind e) {
  switch (e) {
    case FitParameterKind::Speed: return "speed";
    case FitParameterKind::Heading: return "heading";
    case FitParameterKind::ImpactOffset: return "impact_offset";
    case FitParameterKind::ContactAngle: return "contact_angle";
    case FitParameterKind::Restitution: return "restitution";
    case FitParameterKind::Friction: return "friction";
    case FitParameterKind::RoadFriction: return "road_friction";
    case FitParameterKind::Brake: return "brake";
    case FitParameterKind::Steer: return "steer";
    case FitParameterKind::YawInertia: return "yaw_inertia";
  }
  return {};
}

std::string_view name(FitTargetKind e) {
  switch (e) {
    case FitTargetKind::Rest: return "rest";
    case FitTargetKind::PathPoint: return "path_point";
    case FitTargetKind::ImpactPoint: return "impact_point";
    case FitTargetKind::Dv: return "dv";
    case FitTargetKind::Domega: return "domega";
    case FitTargetKind::Bound: return "bound";
    case FitTargetKind::Speed: return "speed";
    case FitTargetKind::EdrDv: return "edr_dv";
  }
  return {};
}

std::string_view name(FitBoundQuantity e) {
  switch (e) {
    case FitBoundQuantity::ImpactSpeed: return "impact_speed";
    case FitBoundQuantity::Dv: return "dv";
    case FitBoundQuantity::Domega: return "domega";
    case FitBoundQuantity::TimeToRest: return "time_to_rest";
    case FitBoundQuantity::PathLength: return "path_length";
  }
  return {};
}

std::string_view name(FitGlobalAlgorithm e) {
  switch (e) {
    case FitGlobalAlgorithm::DirectL: return "GN_DIRECT_L";
    case FitGlobalAlgorithm::Crs2Lm: return "GN_CRS2_LM";
    case FitGlobalAlgorithm::Mlsl: return "MLSL";
    case FitGlobalAlgorithm::None: return "none";
  }
  return {};
}

std::string_view name(FitLocalAlgorithm e) {
  switch (e) {
    case FitLocalAlgorithm::Bobyqa: return "LN_BOBYQA";
    case FitLocalAlgorithm::Sbplx: return "LN_SBPLX";
  }
  return {};
}

std::string_view name(FitProfileMode e) {
  switch (e) {
    case FitProfileMode::Reoptimize: return "reoptimize";
    case FitProfileMode::Fixed: return "fixed";
    case FitProfileMode::None: return "none";
  }
  return {};
}

std::string_view side_name(Side side) { return name(side); }

}  // namespace crashfit::scenario
