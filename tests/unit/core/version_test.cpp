#include "core/version.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/log.hpp"

namespace uwx {

TEST(Version, LineNamesVersionAndCommit) {
  const std::string commit = git_commit();
  ASSERT_FALSE(commit.empty());
  const std::string date = git_commit_date();
  const std::string want =
      std::string("uwx ") + version() + " (git " + commit + (date.empty() ? "" : ", " + date) + ")";
  EXPECT_EQ(version_line("uwx"), want);
  // Without a commit there is no date; with one, it is a YYYY-MM-DD date.
  if (commit == "unknown")
    EXPECT_EQ(date, "");
  else
    EXPECT_EQ(date.size(), 10u) << date;
}

TEST(FormatDuration, SecondsMinutesHours) {
  EXPECT_EQ(format_duration(3.44), "3.4s");
  EXPECT_EQ(format_duration(123.0), "2m03s");
  EXPECT_EQ(format_duration(3723.0), "1h02m03s");
  EXPECT_EQ(format_duration(-1.0), "?");
}

}  // namespace uwx
