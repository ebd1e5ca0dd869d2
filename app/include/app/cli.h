#pragma once
// The command line, as a function of its arguments and two streams, so the tests drive exactly what
// the executable runs. Exit codes: 0 success, 1 a failed computation, 2 bad input (DEVELOPERS.md).
#include <ostream>
#include <string>
#include <vector>

namespace crashfit::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitComputation = 1;
inline constexpr int kExitBadInput = 2;

// args[0] is the program name.
int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace crashfit::app
