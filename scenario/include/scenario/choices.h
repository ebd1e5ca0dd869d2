#pragma once
// The choices a scenario file names by a string (docs/scenario-format.md), each defined once: the
// schema (the section headers of scenario.h) stores them and the models that act on them (tire/, sim/,
// vehicle/) use the same enumerations, including only this header, not the schema. The physics of
// each choice is documented where it is computed.
//
// (This header includes nothing: the section headers and the models include it.)
namespace crashfit::scenario {

// What one wheel does after the impact ([vehicles.wheels]; the forces: tire/tire.h).
enum class WheelMode {
  FreeRolling,  // "free": rolls; rolling resistance and lateral (cornering) force only
  Braked,       // "braked": braked with a fraction of the available friction μ·Fz
  Locked,       // "locked": does not turn: slides against the contact patch's velocity
  Gone,         // "gone": torn off: no tire force
};

// The tire model of the trajectory to rest ([trajectory] tire_model; the physics: tire/tire.h).
enum class TireModel {
  LinearSaturating,  // "linear": Steffan & Moser (SAE 960886), as PC-Crash uses it
  Brush,             // "brush": the combined-slip brush model (Fiala; Pacejka, ch. 3)
};

// The impulse model of an impact (impact.model; the physics: sim/impulse.h).
enum class ImpactModel {
  FullImpact,  // "full": Brach / Kudlich-Slibar, no tangential slip at separation (critical ratio)
  GivenRatio,  // "ratio": Brach / Kudlich-Slibar with a given impulse ratio P_t/P_n
  Isotropic,   // "isotropic": the paper's v_rel,f = −ε·v_rel,i (eq. 98)
};

// A point of a crush profile (vehicle/crush_profile.h): where an impulse centroid is taken from, or
// where a fit's impact_point target is.
enum class CrushPoint {
  MaxCrush,  // "max_crush": the deepest station, on the crushed surface
  Centroid,  // "centroid": the area centroid of the crushed region
};

// The shape of a distribution: an uncertain input's ([[uncertainty.inputs]] distribution) and a fit
// parameter's prior ([[fit.parameters]] prior); the sampling: uncertainty/rng.h.
enum class DistributionKind {
  Uniform,     // "uniform"
  Normal,      // "normal", truncated
  Triangular,  // "triangular"
};

// The axes an EDR's reading, or the offsets of its position, are given in.
enum class EdrAxes {
  Vehicle,  // "vehicle": the vehicle frame B (x forward, y right), as the paper's Table 1
  Module,   // "module": the module's own axes, whose x axis is yawed by the mounting yaw from B's x
};

}  // namespace crashfit::scenario
