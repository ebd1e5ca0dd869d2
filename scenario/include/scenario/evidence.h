#pragma once
// [evidence] of a scenario file (docs/scenario-format.md): what was documented about the crash
// (impact speeds, rest positions, accelerometer Δv, yaw rates, crush profiles), in SI, each with its
// source.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geom/frames.h"
#include "scenario/choices.h"
#include "units/input_error.h"

namespace crashfit::scenario {

using geom::Vec2;

struct ImpactSpeedEvidence {
  std::string vehicle;
  double speed_mps = 0.0;
  std::string source;
  InputLocation where;
};

// A documented rest position: a full pose (X, Y, heading in the earth frame) and/or a partial one
// (CG displacement from the impact position and total, unwrapped rotation).
struct RestEvidence {
  std::string vehicle;
  std::optional<Vec2> position_W_m;
  std::optional<double> heading_rad;
  std::optional<double> cg_displacement_m;
  std::optional<double> rotation_rad;  // unwrapped, positive clockwise seen from above
  std::string source;
  InputLocation where;
};

enum class AccelFrame {
  Local,   // components in the vehicle frame, integrated without removing the yaw during the pulse
  Global,  // components in the impact-time vehicle axes, corrected for yaw during the pulse
};

// Δv measured by a laboratory accelerometer (the paper's Table 4).
struct AccelerometerEvidence {
  std::string vehicle;
  std::string id;
  Vec2 r_BA_m = Vec2::Zero();  // where it was mounted, vehicle frame
  AccelFrame frame = AccelFrame::Local;
  Vec2 dv_mps = Vec2::Zero();
  std::optional<Vec2> dv_uncertainty_mps;  // ± per component
  std::string source;
  InputLocation where;
};

struct YawRateEvidence {
  std::string vehicle;
  std::optional<double> peak_radps;
  std::optional<double> pulse_rotation_rad;  // rotation during the crash pulse
  std::optional<double> total_rotation_rad;  // impact to rest, unwrapped
  std::string source;
  InputLocation where;
};

enum class Side { Front, Rear, Left, Right };

// "front", "rear", "left", "right": the spelling of the scenario file.
std::string_view side_name(Side side);

// A crush profile (L, D, C1..Cn) in the paper's Table 2 convention: the n stations are equally
// spaced over the length L, centred at offset D along the damaged side (x for Left/Right, y for
// Front/Rear), C1 at D - L/2; each depth is measured inward from the undamaged surface.
struct CrushProfileEvidence {
  std::string vehicle;
  std::string label;  // e.g. "contact damage only"
  Side side = Side::Right;
  double length_m = 0.0;         // L
  double offset_m = 0.0;         // D
  std::vector<double> depths_m;  // C1..Cn, n >= 2
  std::string source;
  InputLocation where;
};

struct Evidence {
  std::vector<ImpactSpeedEvidence> impact_speeds;
  std::vector<RestEvidence> rests;
  std::vector<AccelerometerEvidence> accelerometers;
  std::vector<YawRateEvidence> yaw_rates;
  std::vector<CrushProfileEvidence> crush_profiles;
};

}  // namespace crashfit::scenario
