#include "core/version.hpp"

#include <fmt/core.h>

#include "uwx_build_info.hpp"  // generated at build time by cmake/git_version.cmake

namespace uwx {

const char* version() {
  return UWX_VERSION;
}

const char* git_commit() {
  return UWX_GIT_COMMIT;
}

const char* git_commit_date() {
  return UWX_GIT_DATE;
}

std::string version_line(std::string_view program) {
  const std::string_view date = git_commit_date();
  if (date.empty()) return fmt::format("{} {} (git {})", program, version(), git_commit());
  return fmt::format("{} {} (git {}, {})", program, version(), git_commit(), date);
}

}  // namespace uwx
