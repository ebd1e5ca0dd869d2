#pragma once
// Output of `crashfit map`: the paper's Figures 27-32 as SVG heat maps (edr/position_map.h), a
// summary table in display units, and SI JSON with the grid values, the R0 line and point, the
// zero corridors and the zero box.
//
// Every picture is drawn seen from above, x (forward) to the right and y (the right side) down the
// page, like every other crashfit picture (CONVENTIONS.md). The paper's figures are seen from below
// the vehicle, so they are mirrored top-to-bottom relative to these; each picture says so.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "edr/position_map.h"
#include "scenario/scenario.h"
#include "units/units.h"

namespace crashfit::report {

struct MapViewDef {
  double map_width_px = 900.0;  // width of one heat map; its height follows from the vehicle's shape
  int colour_bands = 20;        // the colour scale's number of bands
  double scale_factor = 2.0;    // the colour scale runs from 0 to this times |Δv_CG,true| (rounded up)
};
// map_width_px = 900 (a page width on screen with the colour scale beside it); colour_bands = 20
// (steps of 5 % of the scale: readable contours without a gradient the eye cannot compare);
// scale_factor = 2 (the truth sits mid-scale, and the blow-up near the R0 line saturates in the
// top colour, which the scale labels as "or more"). Returns MapViewDef{}.
MapViewDef map_view_defaults();

// One figure (two maps: |Δv_x| on top, |Δv_y| below, as the paper's) as an SVG document.
std::string map_svg(const scenario::Scenario& s, const edr::MapTruth& truth, const edr::MapFigure& f,
                    units::DisplaySystem display, const MapViewDef& def);

// The summary: the truth, the R0 line's crossing of the centre line and its distance behind the
// front axle, the R0 point, the corridors and the zero box of each figure.
std::string map_table(const scenario::Scenario& s, const edr::MapTruth& truth, const std::vector<edr::MapFigure>& figs,
                      units::DisplaySystem display);

// SI JSON. Grid values are arrays of rows (one per y), null where |R| is too small for an estimate.
nlohmann::json map_json(const scenario::Scenario& s, const edr::MapTruth& truth, const std::vector<edr::MapFigure>& figs,
                        const edr::PositionMapDef& def, const std::string& version);

}  // namespace crashfit::report
