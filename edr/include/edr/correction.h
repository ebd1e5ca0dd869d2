#pragma once
// The paper's closed-form correction of an off-axis EDR Δv to the CG (Scurlock, Rich & Poe,
// "Corrections to Off-Axis Δv Measurements from Event Data Recorders", eqs. 61-105 and
// Appendices 1-2). Plain data in, plain data out, SI units, vehicle frames of CONVENTIONS.md.
// Vehicle 1 is the vehicle that carries the EDR; vehicle 2 is the other one.
#include <optional>

#include "geom/frames.h"

namespace crashfit::edr {

using geom::Mat2;
using geom::Vec2;

// One rigid body as the impulse model of eqs. (56)-(61) sees it.
struct BodyParams {
  double mass_kg = 0.0;           // m_k > 0
  double yaw_inertia_kgm2 = 0.0;  // I_k = m_k·k_k² > 0
  Vec2 r_P_m = Vec2::Zero();      // impulse centroid P in the body's own frame, from its CG
};

struct CorrectionInput {
  BodyParams body_1;              // carries the EDR
  BodyParams body_2;              // the other vehicle
  double heading_2_in_1_rad = 0;  // ψ2 − ψ1 (Appendix 2's θ2)
  double restitution = 0;         // ε of eq. (98)
  Vec2 r_BA_m = Vec2::Zero();     // EDR position A in vehicle 1's frame B, from its CG
  Vec2 dv_1A_mps = Vec2::Zero();  // EDR Δv reading at A, in vehicle 1's axes
};

// Thresholds on |R| (eq. 79). Near the R0 line the correction divides the reading by a small |R|
// and amplifies any EDR error by (d−b)/|R| and (a−c)/|R| (eqs. 124-125).
struct CorrectionDef {
  double singular_det_R = 0.01;  // |R| at or below this is refused (status Singular)
  double warn_det_R = 0.25;      // |R| below this is computed but flagged (status NearSingular)
  // Both are compared with the absolute value of the determinant: an EDR beyond the R0 line has
  // a negative |R| and is as well conditioned as one at the same distance on the near side.
};
// singular_det_R = 0.01 (reading errors amplified more than ~100x: no usable answer);
// warn_det_R = 0.25 (amplified more than ~4x: the result is flagged in every output). Both
// dimensionless; the in-class values above, so CorrectionDef{} == correction_defaults().
CorrectionDef correction_defaults();

enum class CorrectionStatus {
  Ok,
  NearSingular,  // computed, but |R| < warn_det_R
  Singular,      // |R| <= singular_det_R: only R, |R| and the R0-line distance are filled
  NoImpulse,     // the corrected Δv at the CG is zero: no impulse direction exists
  // Added: a mass or yaw inertia that is not finite and > 0, a non-finite position, reading or
  // heading, a restitution outside [0, 1], or a result that overflowed. Nothing else is filled
  // (R, det_R and the distance keep their defaults).
  InvalidInput,
};

// Added: the tolerance below which a cosine between two unit vectors (closing_speed_along, the
// A and B of Appendix 1) or the sine of a law-of-sines angle counts as zero.
inline constexpr double kDirectionTolerance = 1e-9;

// The R0 line of eqs. (106)-(107): the EDR positions where |R| = 0, i.e. r_P·r_A = −k². It is
// perpendicular to r_P, on the far side of the CG from the impulse centroid.
struct R0Line {
  Vec2 point_m = Vec2::Zero();  // the line's point nearest the CG: −k²·r_P/|r_P|²
  Vec2 direction = Vec2::Zero();  // unit vector along the line: (−r_Py, r_Px)/|r_P|
};

// Everything eqs. (67)-(105) give for one EDR.
struct Corrected {
  Vec2 dv_1_mps = Vec2::Zero();  // Δv at vehicle 1's CG, vehicle 1's frame (eqs. 81-82)
  double dv_1_mag_mps = 0;
  double domega_1_radps = 0;     // eq. (67), positive clockwise seen from above
  double pdof_1_rad = 0;         // direction of the impulse on vehicle 1, from +x towards +y (eq. 84)
  double lever_arm_1_m = 0;      // (r_P × Δv̂), signed; eq. (86) is its magnitude
  double gamma_1 = 0;            // eq. (92)
  Vec2 dv_2_in_1_mps = Vec2::Zero();  // vehicle 2's Δv from momentum (eq. 102), vehicle 1's frame
  Vec2 dv_2_mps = Vec2::Zero();       // the same in vehicle 2's own frame (Appendix 2)
  double dv_2_mag_mps = 0;
  double domega_2_radps = 0;     // eq. (67) for vehicle 2
  double pdof_2_rad = 0;         // in vehicle 2's frame
  double lever_arm_2_m = 0;
  double gamma_2 = 0;
  double closing_speed_pdof_mps = 0;         // |v_rel,i · Δv̂1| from both Δv, eq. (101)
  double closing_speed_pdof_one_dv_mps = 0;  // the same from vehicle 1's Δv alone, eq. (105)
  Vec2 sensitivity = Vec2::Zero();  // ((d−b)/|R|, (a−c)/|R|), eqs. (124)-(125)
};

struct CorrectionResult {
  CorrectionStatus status = CorrectionStatus::Ok;
  Mat2 R = Mat2::Identity();  // eq. (71): Δv_A = R·Δv_CG
  double det_R = 1;           // eq. (79)
  double distance_to_r0_line_m = 0;  // of the EDR position from the R0 line
  // Added: false when r_P = 0 (an impulse through the CG: R = identity, no R0 line); the distance
  // is then 0 and means nothing.
  bool has_r0_line = true;
  std::optional<Corrected> corrected;  // absent when status is Singular or NoImpulse
};

// The matrix R of eqs. (71)/(74) for EDR position r_A, impulse centroid r_P, radius of gyration².
Mat2 reading_matrix(const Vec2& r_P_m, const Vec2& r_BA_m, double k_sq_m2);

// Whether correct() computes the two PDOF angles (eq. 84's direction as an angle: one atan2 each,
// about half of a correction's time). Every other output is computed either way.
enum class PdofAngles {
  Compute,
  Skip,  // pdof_1_rad and pdof_2_rad are left 0; the directions are dv_1_mps and dv_2_mps
};

// The full correction for one EDR (eqs. 67-105), PDOF angles included. Never produces inf or NaN:
// a singular R or a zero Δv is a status.
CorrectionResult correct(const CorrectionInput& in, const CorrectionDef& def);

// The same for a caller that already has vehicle 2's frame, rot_2_in_1 = geom::rot(
// in.heading_2_in_1_rad) (Appendix 2's M is its transpose), and says whether it needs the PDOF
// angles: the Monte Carlo's trial, which samples the heading and needs its cosine and sine for the
// closing direction as well, computes them once. Every output it computes is bit for bit the one
// correct(in, def) gives. Precondition: rot_2_in_1 is geom::rot(in.heading_2_in_1_rad).
CorrectionResult correct(const CorrectionInput& in, const CorrectionDef& def, const geom::Rot& rot_2_in_1,
                         PdofAngles angles);

// eq. (76): the reading an ideal EDR at r_A would record for a CG Δv (forward model, for maps and
// round trips).
Vec2 reading_at(const Vec2& dv_cg_mps, const Vec2& r_P_m, const Vec2& r_BA_m, double k_sq_m2);

// eqs. (106)-(107). Precondition: r_P ≠ 0 (an impulse through the CG has no R0 line); if it is
// violated both vectors are returned as zero.
R0Line r0_line(const Vec2& r_P_m, double k_sq_m2);

// eqs. (113)-(117): the point of the vehicle whose velocity the impulse does not change. nullopt
// when Δω = 0 (a central impulse: no such point).
std::optional<Vec2> r0_point(const Vec2& dv_cg_mps, const Vec2& r_P_m, double k_sq_m2);

// Closing speed along a known closing direction (Appendix 2): the eq. (101) component divided by
// |cos φ|, φ the angle between Δv̂1 and the closing-velocity direction. nullopt when the two are
// perpendicular (cos φ = 0: the component gives no information on the speed), or either direction
// is zero or not finite. The directions need not be unit vectors (Δv1 itself will do).
std::optional<double> closing_speed_along(double closing_speed_pdof_mps, const Vec2& dv_1_hat,
                                          const Vec2& closing_dir_1);

// Appendix 1: resolving the closing-velocity ambiguity A·x + B·y = C with x = |v1,i|, y = |v2,i|.
// All directions are unit vectors in vehicle 1's frame.
struct ClosingAmbiguity {
  double C_mps = 0;       // the eq. (101) closing-velocity component
  Vec2 dv_1_hat;          // Δv̂1
  Vec2 dv_2_hat;          // Δv̂2 = −Δv̂1 by eq. (102)
  Vec2 v_1i_hat;          // pre-impact velocity directions
  Vec2 v_2i_hat;
  double dv_1_mag_mps = 0;  // |Δv1|, |Δv2| at the CGs
  double dv_2_mag_mps = 0;
};
struct PreImpactSpeeds {
  double speed_1_mps = 0;
  double speed_2_mps = 0;
};
// One vehicle (1 or 2) was at rest. nullopt when the mover's velocity is perpendicular to Δv̂1.
std::optional<PreImpactSpeeds> speeds_one_at_rest(const ClosingAmbiguity& g, int vehicle_at_rest);
// The departure direction v̂_f of vehicle `known` (1 or 2) is known: the law of sines gives that
// vehicle's speed, and A·x + B·y = C the other's. nullopt when the triangle is degenerate.
std::optional<PreImpactSpeeds> speeds_known_departure(const ClosingAmbiguity& g, int known,
                                                      const Vec2& v_f_hat);

}  // namespace crashfit::edr
