// The EDR position maps' output (report/map_report.h): the picture's documented defaults.
#include "report/map_report.h"

#include <gtest/gtest.h>

#include "tests/support/defaults.h"

namespace crashfit::report {
namespace report_map_report_test {

TEST(MapReport, ViewDefaultsAreTheDocumentedOnes) {
  const MapViewDef in_class{}, from_function = map_view_defaults();
  test::expect_default(in_class.map_width_px, from_function.map_width_px, 900.0, "map_width_px");
  test::expect_default(in_class.colour_bands, from_function.colour_bands, 20, "colour_bands");
  test::expect_default(in_class.scale_factor, from_function.scale_factor, 2.0, "scale_factor");
}

}  // namespace report_map_report_test
}  // namespace crashfit::report
