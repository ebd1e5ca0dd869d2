// The terminal tables (report/table.h): columns as wide as their widest cell counted in code points
// (so "Δv" lines up like ASCII), two spaces apart, numbers right-aligned, a rule under the header and
// no trailing spaces.
#include "report/table.h"

#include <gtest/gtest.h>

#include <string>

namespace crashfit::report {
namespace report_table_test {

TEST(Table, AlignsColumnsByCodePoints) {
  const Table t{{"Δv", "value"}, {{"a", "1.5"}, {"long name", "12.25"}}, {false, true}};
  EXPECT_EQ(render(t),
            "Δv         value\n"
            "----------------\n"
            "a            1.5\n"
            "long name  12.25\n");
}

TEST(Table, ShortRowsAndLeftColumnsHaveNoTrailingSpaces) {
  const Table t{{"a", "b"}, {{"x"}, {"yy", "z"}}, {}};
  EXPECT_EQ(render(t),
            "a   b\n"
            "-----\n"
            "x\n"
            "yy  z\n");
}

}  // namespace report_table_test
}  // namespace crashfit::report
