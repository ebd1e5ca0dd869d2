#pragma once
// Shared by the command-line tests (tests/app_*_test.cpp): the CLI run in-process, exactly as the
// executable runs it, with its exit code and both streams; the bundled scenario, and a copy of it
// with one text replaced. Needs CRASHFIT_SOURCE_DIR (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.h"
#include "tests/support/bundled.h"

namespace crashfit::test_support {

struct CliRun {
  int code;
  std::string out, err;
};

// `args` without the program name.
inline CliRun run(std::vector<std::string> args) {
  args.insert(args.begin(), "crashfit");
  std::ostringstream out, err;
  const int code = app::run_cli(args, out, err);
  return {code, out.str(), err.str()};
}

inline std::string read(const std::string& path) {
  std::ifstream f(path);
  return {std::istreambuf_iterator<char>(f), {}};
}

// The bundled IPTM 2018 test 3 scenario.
using crashfit::test::kIptm;

// A copy of the bundled scenario with one text replaced, written to a temporary file
// crashfit_cli_<name>.toml.
inline std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = read(kIptm);
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "the bundled scenario no longer contains: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const auto path = (std::filesystem::temp_directory_path() / ("crashfit_cli_" + name + ".toml")).string();
  std::ofstream(path) << text;
  return path;
}

}  // namespace crashfit::test_support
