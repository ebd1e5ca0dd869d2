#pragma once
// Where in a vehicle an EDR can be trusted: the forward-evaluation maps of the paper's "Threshold
// Effects" section (Scurlock, Rich & Poe, Figures 27-32). For a known (true) Δv at the CG and
// impulse centroid, every EDR position of a grid gets
//   1. the reading an ideal EDR there records, eqs. (76)-(77): Δv_A = R·Δv_CG;
//   2. optionally that reading degraded by the EDR error model of Figures 19-20 (an EDR that
//      follows the upper bound of the Δv corridor: no reading below the threshold, the offset
//      subtracted above it, 1/(1 + upper) beyond the offset/upper breakpoint), on both components
//      or on the longitudinal one only (Figure 31);
//   3. optionally the corrections added back (Figure 30: a zero reading becomes the offset);
//   4. the estimate at the CG, eqs. (81)-(82): Δv_CG,Est = R⁻¹·Δv_A,Est.
// The hypothetical EDRs of the grid have their axes along the vehicle's (the paper's maps), so
// "longitudinal" is the vehicle's x component.
//
// Everything is SI and in the vehicle frame B of CONVENTIONS.md (x forward, y right, origin at
// the CG). map_cell() allocates nothing; position_map() allocates only the grid it returns.
#include <optional>
#include <string>
#include <vector>

#include "edr/correction.h"
#include "scenario/scenario.h"

namespace crashfit::edr {

// How the ideal reading is degraded before the correction.
enum class MapDegradation {
  None,                     // the ideal reading (Figures 27, 32a)
  UpperCorridor,            // both components follow the corridor's upper bound (Figures 29, 30)
  UpperCorridorLongitudinal,  // only the x component does; y is ideal (Figures 31, 32b-d)
};

// One map: the truth and what is done to the readings.
struct MapInput {
  Vec2 dv_cg_true_mps = Vec2::Zero();  // true Δv at the CG, vehicle frame
  Vec2 r_P_m = Vec2::Zero();           // impulse centroid, vehicle frame
  double k_sq_m2 = 0.0;                // radius of gyration squared, I/m (> 0)
  MapDegradation degradation = MapDegradation::None;
  bool add_corrections = false;        // Figure 30: the inverse of the degradation added back
  // The corridor's threshold, offset and upper fraction (Figures 19-20); read only when
  // degradation != None. Physical data of the EDR model, no default: scenario::paper_corridor()
  // gives the paper's 4.4 kph, 2.9 kph and 17 %.
  scenario::CorridorSpec corridor;
};

// The reading an EDR that follows the corridor's upper bound records for a true component v
// (Figures 19-20 and the text after them): 0 for |v| < threshold; sign(v)·(|v| − offset) up to
// the breakpoint where the upper bound's pieces meet, |v| = (1 + upper)·offset/upper
// (19.96 kph for the paper's corridor); sign(v)·|v|/(1 + upper) beyond. It is the inverse of
// the upper bound max(threshold, |d| + offset, (1 + upper)·|d|) wherever that has one.
double upper_corridor_reading(double true_mps, const scenario::CorridorSpec& c);

// The correction added back to a reading d (Figure 30): the inverse of upper_corridor_reading
// for a non-zero reading, sign(d)·(|d| + offset) up to |d| = offset/upper and (1 + upper)·d
// beyond; a zero reading has no sign and becomes +offset, as the paper's Figure 30 takes it
// ("the correction applied in this region takes 0 kph -> 2.9 kph").
double corrected_reading(double reading_mps, const scenario::CorridorSpec& c);

// Map options (not physical data).
struct PositionMapDef {
  double grid_step_m = 0.0254;  // spacing of the EDR positions, both directions
  double singular_det_R = CorrectionDef{}.singular_det_R;  // |R| at or below this: no estimate
};
// grid_step_m = 1 in = 0.0254 m (a module is some 4 in across: Table 3's ±4 in, ±2 in; a finer
// grid only resolves the R0 line's blow-up more sharply); singular_det_R = 0.01 (dimensionless),
// the same as correction_defaults() (reading errors amplified more than ~100x).
// PositionMapDef{} == position_map_defaults().
PositionMapDef position_map_defaults();

// A regular grid: x_i = x0 + i·step (i < nx), y_j = y0 + j·step (j < ny).
struct MapGrid {
  double x0_m = 0.0;
  double y0_m = 0.0;
  double step_m = 0.0;
  int nx = 0;
  int ny = 0;
  Vec2 position(int i, int j) const { return Vec2(x0_m + i * step_m, y0_m + j * step_m); }
};

// The grid covering the box [x_min, x_max] × [y_min, y_max] with the given step, centred on it
// (so a box symmetric about y = 0 gives a grid symmetric about y = 0). Precondition: step > 0 and
// the box is not empty.
MapGrid covering_grid(double x_min_m, double x_max_m, double y_min_m, double y_max_m, double step_m);

struct MapCell {
  Vec2 reading_true_mps = Vec2::Zero();  // eqs. (76)-(77)
  Vec2 reading_est_mps = Vec2::Zero();   // degraded, then corrected when asked
  double det_R = 1.0;                    // eq. (79)
  bool defined = false;                  // |det_R| > singular_det_R
  Vec2 dv_cg_est_mps = Vec2::Zero();     // eqs. (81)-(82); zero when !defined
};

// One EDR position. Allocation-free.
MapCell map_cell(const MapInput& c, const Vec2& r_BA_m, double singular_det_R);

// The zero corridors and the zero box of the paper's "Threshold Effects" section: the EDR
// positions whose true reading component lies below the threshold, so that an EDR there records
// zero. With Δv_A = (Δv_x − Δω·r_Ay, Δv_y + Δω·r_Ax) (eq. 55 with ω × r = ω·(−r_y, r_x)):
//   Δv_A,y = 0 corridor: (−Δv_y − Δv_thr)/Δω <= r_Ax <= (−Δv_y + Δv_thr)/Δω, any r_Ay;
//   Δv_A,x = 0 corridor: (Δv_x − Δv_thr)/Δω <= r_Ay <= (Δv_x + Δv_thr)/Δω, any r_Ax;
// (bounds swapped when Δω < 0). Their intersection, the zero box, has sides 2·Δv_thr/|Δω| and
// is centred on the R0 point (−Δv_y/Δω, Δv_x/Δω) of eqs. (113)-(114).
struct ZeroCorridors {
  double domega_radps = 0.0;        // eq. (67)
  double x_lo_m = 0.0, x_hi_m = 0.0;  // the Δv_A,y zero corridor, along x
  double y_lo_m = 0.0, y_hi_m = 0.0;  // the Δv_A,x zero corridor, along y
  Vec2 box_centre_m = Vec2::Zero();
  double box_side_m = 0.0;          // 2·Δv_thr/|Δω|
};
// nullopt when Δω = 0 (a central impulse: a corridor is either empty or the whole plane).
std::optional<ZeroCorridors> zero_corridors(const Vec2& dv_cg_mps, const Vec2& r_P_m, double k_sq_m2,
                                            double threshold_mps);

struct PositionMap {
  MapInput input;
  MapGrid grid;
  std::vector<MapCell> cells;  // row-major: cells[j·nx + i] at grid.position(i, j)
  std::optional<R0Line> r0_line;         // eqs. (106)-(107); nullopt when r_P = 0
  std::optional<Vec2> r0_point_m;        // eqs. (113)-(117); nullopt when Δω = 0
  std::optional<ZeroCorridors> zero;     // for input.corridor.threshold_mps
};

// The whole grid. Precondition: c.k_sq_m2 > 0 and grid.nx, grid.ny > 0.
PositionMap position_map(const MapInput& c, const MapGrid& grid, const PositionMapDef& def);

// ---------------------------------------------------------------------------------------------
// The paper's Figures 27-32 for a scenario vehicle.

// Where the true Δv at the CG comes from: an accelerometer of the scenario's evidence mounted at
// the CG of the vehicle. The paper's Figure 27 uses the local one, (1.04, −6.30) mph, and Figures
// 29-30 the global one, (1.31, −6.14) mph.
struct MapTruth {
  const scenario::VehicleSpec* vehicle = nullptr;
  const scenario::AccelerometerEvidence* accelerometer = nullptr;
  Vec2 r_P_m = Vec2::Zero();  // the vehicle's impulse centroid ([impact])
  double k_sq_m2 = 0.0;       // yaw inertia (vehicle::yaw_inertia) over mass
};

// An accelerometer counts as at the CG when it is within this distance of it (1 mm: below any
// mounting measurement).
inline constexpr double kAtCgTolerance_m = 1e-3;

// The truth from the accelerometer with id `accelerometer_id`, or, when it is empty, from the
// first accelerometer with frame "global" at the CG of a vehicle in the impact, else the first
// "local" one at the CG. Throws InputError when the scenario has no [impact], no such
// accelerometer, an accelerometer away from the CG (its reading is not Δv_CG), or a vehicle
// outside the impact. Precondition: the centroids are resolved.
MapTruth map_truth(const scenario::Scenario& s, const std::string& accelerometer_id);

struct MapFigure {
  std::string id;     // "fig27", "fig28", ..., "fig32d"
  std::string title;  // what it shows, naming the paper's figure
  // Figure 28 shows the true readings (the zero corridors are where they are below the
  // threshold); every other figure shows the estimates at the CG.
  bool shows_readings = false;
  PositionMap map;
};

// The sweep of Figure 32: |Δv| = 5 mph.
inline constexpr double kPdofSweepDvMph = 5.0;

// Figures 27, 28, 29, 30, 31a-b and 32a-d over the grid covering the vehicle's outline
// (vehicle::vehicle_outline; throws its InputError when the outline cannot be built). The
// corridor is the scenario's [uncertainty.corridor] when it has a threshold (paper or custom),
// else scenario::paper_corridor(). Figure 32 keeps the impulse centroid and turns Δv_CG to the
// PDOFs −90°, −135° and −45° at |Δv| = 5 mph (the paper's impulse from the right, Δv_y < 0 in the
// truth); when the truth has Δv_y > 0 (an impulse from the left) the sweep is mirrored to +90°,
// +135° and +45°.
std::vector<MapFigure> paper_figures(const scenario::Scenario& s, const MapTruth& truth, const PositionMapDef& def);

// The corridor paper_figures uses.
scenario::CorridorSpec map_corridor(const scenario::Scenario& s);

}  // namespace crashfit::edr
