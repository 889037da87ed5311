#pragma once
#include <string>
#include <string_view>

namespace uwx {
/// Version string of the library ("0.1.0").
const char* version();
/// The git commit the library was built from (`git describe --always --dirty`: "9240bf5", or
/// "9240bf5-dirty" with uncommitted changes); "unknown" when built outside a git checkout.
const char* git_commit();
/// The date of that commit ("2026-12-18"); "" when unknown.
const char* git_commit_date();
/// "uwx 0.1.0 (git 9240bf5, 2026-12-18)", or "uwx 0.1.0 (git unknown)": what `--version` prints.
std::string version_line(std::string_view program);
}  // namespace uwx
