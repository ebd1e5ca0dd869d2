#pragma once
// A to-scale plan view of the event as SVG: outlines at impact with the impact point and the
// impulse direction on each vehicle (its PDOF), CG paths with outlines at intervals, outlines at
// rest, the documented rest positions, friction zones, obstacles, a scale bar and an axes marker. Drawn as seen from above, X to the right and Y down the page (SVG's own
// orientation), so a positive yaw turns clockwise on screen (CONVENTIONS.md).
#include <string>

#include "scenario/scenario.h"
#include "sim/event.h"
#include "units/units.h"

namespace crashfit::report {

struct PlanViewDef {
  double width_px = 0.0;             // drawing width; the height follows from the extent
  double outline_interval_s = 0.0;   // outlines drawn along each path at this interval
  // Adds a layer for playback (report/html_report.h): one outline per vehicle, class
  // "playback-vehicle", at the impact pose, for a script to move along the path. The layer
  // (<g class="playback">) carries the drawing's scale as data attributes, so the script places an
  // earth-frame point p_W at px = (X − data-origin-x-m)·data-px-per-m and
  // py = data-top-px + (Y − data-origin-y-m)·data-px-per-m.
  bool playback_layer = false;
  double font_px = 0.0;  // the text size in drawing units; the titles and spacing follow it
};
// width_px = 1000 (a page width on screen); outline_interval_s = 0.25 s (a spin-out of 1-3 s then
// shows 4-12 outlines, enough to read the rotation without clutter); playback_layer = false (a
// static picture, as `crashfit simulate --out` writes); font_px = 13 (a screen's body text when the
// drawing is shown at its width).
PlanViewDef plan_view_defaults();

// The colour a vehicle is drawn in: k = 0 for impact.vehicle_1, 1 for impact.vehicle_2 (Okabe &
// Ito's palette, distinguishable for the common colour-vision deficiencies), as "#rrggbb".
const char* vehicle_colour(int k);

// `what` ends the title, after the scenario's name (e.g. "the reconstruction (the fitted event)").
// The captions are folded to the drawing's width; the labels ("... at rest", "PDOF of ...", friction
// zones) are drawn last, with a white halo, over the fills and the playback layer; the playback
// outlines start hidden (visibility="hidden") until a script moves them.
std::string plan_view_svg(const scenario::Scenario& s, const sim::EventResult& e, units::DisplaySystem display,
                          const PlanViewDef& def, const std::string& what = "impact and trajectories to rest");

}  // namespace crashfit::report
