#pragma once
// The physical checks of a scenario, run once after it is read and before any stage (the
// "validate" stage of the pipeline): what the loader cannot check key by key, because it needs the
// body of a vehicle or two sections at once. An impossible input is an InputError that names the
// file, the line, the key, the value as written and the limit it breaks, in the units the file
// uses; a plausible but unusual one is a warning in Scenario::warnings. docs/scenario-format.md,
// "Physical checks", lists them; docs/errors.md has a trigger for each message.
//
// The body of a vehicle is its outline (vehicle_outline: the `outline` polygon, or the rectangle
// of length and width with the front bumper at front_bumper_to_cg). Without width or the bumper
// position the checks use what is known: the bumpers lie beyond the axles, so the body spans at
// most x = a − length to x = length − wheelbase + a (a = cg_to_front_axle).
#include <numbers>

#include "geom/frames.h"
#include "scenario/scenario.h"

namespace crashfit::vehicle {

struct ValidationDef {
  double on_body_tolerance_m = 0.01;         // how far outside the body a point "on" it may lie
  double centroid_outside_m = 0.05;          // an impulse centroid this far outside its own body is refused
  double centroid_depth_error = 0.9;         // ... and one this deep inside (a fraction of the body's inradius)
  double centroid_depth_warning = 0.5;       // warn beyond this fraction without crush data
  double centroid_crush_margin_m = 0.1;      // warn when deeper than the deepest crush there by more
  double max_length_m = 60.0;                // a longer vehicle is refused
  double max_cg_height_m = 3.0;              // a higher CG is refused (also one at or above the width)
  double min_cg_height_warning_m = 0.25;     // warn below
  double inertia_ratio_warning = 2.0;        // warn when I differs from MacInnis's estimate by more than this factor
  double min_areal_density_kgm2 = 40.0;      // warn when mass/(length·width) lies outside these
  double max_areal_density_kgm2 = 2000.0;
  double max_rest_distance_m = 1000.0;       // refuse a rest farther from the impact position
  double rest_deceleration_warning_mps2 = 0.1 * geom::kStandardGravity_mps2;  // warn when a rest lies beyond v²/(2a) of the fastest post-impact speed
  double rest_displacement_mismatch = 0.1;   // warn when position and cg_displacement disagree by more (fraction, at least 0.5 m)
  double rest_rotation_mismatch_rad = 10.0 * (std::numbers::pi / 180.0);  // warn when heading, rotation and total_rotation disagree by more
};
// on_body_tolerance_m = 0.01 m: the rounding of the figures a file gives (7.8 ft is 7.75 to 7.85 ft).
// centroid_outside_m = 0.05 m: the impulse acts on the body's surface or within its crush, and the
//   outline is the undeformed body (a rectangle holds the rounded body), so a centroid outside it
//   by more than measurement rounding is a mistyped coordinate.
// centroid_depth_error = 0.9, centroid_depth_warning = 0.5 (fractions of the inradius, the depth
//   of the body's centre: half the width of a rectangle): an impulse acts on the crushed surface,
//   and no collision a vehicle survives as one body crushes it to within a tenth of its centre
//   line; half way is a severe crush that the file's crush profiles should show.
// centroid_crush_margin_m = 0.1 m: residual crush rebounds by some centimetres from the dynamic
//   crush at which the impulse acted.
// max_length_m = 60 m: longer than a road train (53.5 m), e.g. feet typed for inches.
// max_cg_height_m = 3 m: the legal height of a road vehicle is at most about 4.3 m and its CG lies
//   below mid-height loaded or not (a loaded truck about 2.2 m); and a CG as high as the vehicle
//   is wide is above any road vehicle's roof (cars about 0.3 × the width, loaded trucks 0.9).
// min_cg_height_warning_m = 0.25 m: below the axle of any road vehicle (tyre radius about 0.3 m).
// inertia_ratio_warning = 2: MacInnis et al.'s regression I = 0.1478·m·OL·WB fits measured cars
//   within about ±10 %; a factor of 2 is a unit or typing error.
// min/max_areal_density = 40 / 2000 kg/m²: mass over plan area, from a cyclist with bicycle (83)
//   and a microcar (180) to a loaded concrete mixer (1400); slug for kg gives 14.6 times too much.
// max_rest_distance_m = 1000 m: an input limit; a rest that far from the impact is in another
//   frame or unit.
// rest_deceleration_warning_mps2 = 0.1 g: a vehicle leaving a collision yaws, slides or brakes at
//   more than this (free rolling in a straight line, 0.01-0.02 g, is the exception a warning allows).
// rest_displacement_mismatch = 0.1 (and at least 0.5 m); rest_rotation_mismatch_rad = 10 deg:
//   the same rest measured two ways.
// validation_defaults() returns ValidationDef{}.
ValidationDef validation_defaults();

// Resolves the impulse centroids that come from crush profiles (resolve_impulse_centroids) and
// checks the scenario. Throws InputError at the first impossible input; appends the warnings to
// s.warnings. Every stage runs on a validated scenario (app::load_scenario).
//
// Refused: a vehicle longer than max_length_m, or at least as wide as it is long; a CG height at or
//   above the width or above max_cg_height_m; a radius of gyration sqrt(I/m) of at least half the
//   length (the mass would sit at the bumpers); an EDR or accelerometer outside the body; a crush
//   profile on a side without its datum (width for left and right; the front bumper position for
//   front and rear), longer than that side, with a station off the body, or with a depth of at
//   least the body's extent across; an impulse centroid outside its body, or within a tenth of the
//   inradius of the centre; impact.at_rest naming a vehicle that its [impact.motion_k], an
//   [[evidence.impact_speed]] or a [[fit.parameters]] speed gives a speed (or a yaw rate); a rest
//   farther than max_rest_distance_m from the impact position.
// Warned: a CG lower than min_cg_height_warning_m; a yaw inertia off the MacInnis estimate by more
//   than the factor; an areal density outside its range; a crush depth past the centre line; an
//   impulse centroid deeper than the crush measured there, outside every crush profile of its
//   vehicle, or deeper than centroid_depth_warning without crush data; a rest beyond
//   v²/(2·rest_deceleration_warning) of the fastest post-impact speed the file allows; a rest
//   position, heading or yaw-rate record that disagrees with the rest's displacement or rotation;
//   a departure direction beside at_rest (not read); a Monte Carlo offset box that takes an EDR
//   position or an impulse centroid off its body.
void validate_scenario(scenario::Scenario& s, const ValidationDef& def = validation_defaults());

}  // namespace crashfit::vehicle
