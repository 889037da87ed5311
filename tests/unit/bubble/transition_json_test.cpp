// transition.json read back (bubble/transition_json.cpp): every number round-trips exactly, so
// a restarted explosion run sizes its bubble as the run that wrote the file; bad files are
// refused naming the file and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "bubble/transition.hpp"
#include "io/config_error.hpp"

namespace uwx::bubble {

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

BubbleSizing case1(RmaxChoice choice) {
  TransitionState s;  // thesis Table 3.3 (CASE 1)
  s.t = 0.83e-3;
  s.p0 = 80.330e6;
  s.volume = 4.0 / 3.0 * std::numbers::pi * 0.0446498 * 0.0446498 * 0.0446498;
  s.w = 0.0602;
  s.depth = 3.5;
  s.error = 1.0 / 3.0;  // a number with all 17 digits
  return size_bubble(s, RpParams{}, choice);
}

}  // namespace

TEST(TransitionJson, RoundTripsEveryNumberExactly) {
  for (const RmaxChoice c : {RmaxChoice::mean, RmaxChoice::rayleigh_plesset, RmaxChoice::empirical,
                             RmaxChoice::keller_miksis}) {
    const BubbleSizing a = case1(c);
    const BubbleSizing b = read_transition_json(write_temp("uwx_tj.json", transition_json(a)));
    EXPECT_EQ(b.state.t, a.state.t);
    EXPECT_EQ(b.state.p0, a.state.p0);
    EXPECT_EQ(b.state.volume, a.state.volume);
    EXPECT_EQ(b.state.w, a.state.w);
    EXPECT_EQ(b.state.depth, a.state.depth);
    EXPECT_EQ(b.state.error, a.state.error);
    EXPECT_EQ(b.r0, a.r0);
    EXPECT_EQ(b.r_max_rp, a.r_max_rp);
    EXPECT_EQ(b.r_max_km, a.r_max_km);
    EXPECT_EQ(b.r_max_empirical, a.r_max_empirical);
    EXPECT_EQ(b.r_max_used, a.r_max_used);
    EXPECT_EQ(b.choice, a.choice);
    EXPECT_EQ(b.p_at_r_max, a.p_at_r_max);
    EXPECT_EQ(b.half_period_rp, a.half_period_rp);
    EXPECT_EQ(b.half_period_km, a.half_period_km);
    EXPECT_EQ(b.half_period_empirical, a.half_period_empirical);
    EXPECT_EQ(b.p_ref, a.p_ref);
    EXPECT_EQ(b.sound_speed, a.sound_speed);
    EXPECT_EQ(b.time_to_r_max(), a.time_to_r_max());
  }
}

TEST(TransitionJson, RefusesBadFilesNamingTheKey) {
  const auto message = [](const std::string& path) {
    try {
      read_transition_json(path);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("/nonexistent/transition.json").find("cannot be read"), std::string::npos);
  EXPECT_NE(message(write_temp("uwx_tj_bad.json", "[1, 2")).find("not a transition.json"),
            std::string::npos);
  const std::string j = transition_json(case1(RmaxChoice::mean));
  // j with its first `what` changed to `with`
  const auto edit = [&j](const std::string& what, const std::string& with) {
    const std::size_t at = j.find(what);
    return j.substr(0, at) + with + j.substr(at + what.size());
  };
  EXPECT_NE(message(write_temp("uwx_tj_nop.json", edit("\"P_Rmax\"", "\"P_Rmix\"")))
                .find("\"P_Rmax\" is missing"),
            std::string::npos);
  EXPECT_NE(
      message(write_temp("uwx_tj_choice.json", edit("\"mean\"", "\"median\""))).find("Rmax_choice"),
      std::string::npos);
  EXPECT_NE(message(write_temp("uwx_tj_text.json", edit("\"R0\": ", "\"R0\": x")))
                .find("\"R0\" is missing or not a number"),
            std::string::npos);
}

}  // namespace uwx::bubble
