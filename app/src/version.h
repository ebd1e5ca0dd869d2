#pragma once
namespace crashfit {
// `git describe --always --dirty --tags` of the source tree at build time (cmake/version.cmake),
// or "<project version>-unknown" outside a git checkout. Defined in the generated version.cpp, so
// a new version recompiles one file.
extern const char* const kVersion;
}  // namespace crashfit
