#pragma once
// A plain-text table for terminal output: a header row, aligned columns, numbers right-aligned.
#include <string>
#include <vector>

#include "report/format.h"  // fixed(), which every table cell uses

namespace crashfit::report {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<bool> right_align;  // per column; columns beyond its size are left-aligned
};

// Renders with two spaces between columns and a rule under the header.
std::string render(const Table& t);

}  // namespace crashfit::report
