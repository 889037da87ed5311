#pragma once
// The end of the first rebound (`time.stop_at: rebound`): the bubble stage starts at the first
// volume maximum (Rmax, at rest); fed the bubble.csv volumes in time order, the watch follows them
// through the first minimum to the second maximum and fires once the volume has fallen `drop` V0
// below that maximum, so that the maximum lies in the rows already written. The rebound counts from
// `rise` V0 above the minimum (a plateau of noise at the minimum is not a maximum).
#include <cmath>
#include <limits>

namespace uwx {

class ReboundWatch {
 public:
  explicit ReboundWatch(double rise = 0.05, double drop = 0.01) : rise_(rise), drop_(drop) {}

  /// The volume v at time t; true from the row that ends the rebound on.
  bool feed(double t, double v) {
    if (done_) return true;
    if (!(v0_ > 0)) {
      v0_ = v;
      t0_ = t;
      min_ = {t, v};
      return false;
    }
    if (!rebounding_) {
      if (v < min_.v) min_ = {t, v};
      if (v > min_.v + rise_ * v0_) {
        rebounding_ = true;
        max_ = {t, v};
      }
      return false;
    }
    if (v > max_.v) max_ = {t, v};
    done_ = v < max_.v - drop_ * v0_;
    return done_;
  }

  struct Point {
    double t = 0.0, v = std::numeric_limits<double>::quiet_NaN();
  };
  const Point& minimum() const { return min_; }
  const Point& rebound_maximum() const { return max_; }
  double initial_volume() const { return v0_; }
  /// Once the volume is rising from the minimum: when the second maximum would come if the
  /// pulsation were symmetric about the minimum, t0 + 2 (t_min - t0) (for the progress line's
  /// ETA; the tank runs reach it 1 % later). NaN before.
  double expected_rebound_time() const {
    return rebounding_ ? t0_ + 2.0 * (min_.t - t0_) : std::numeric_limits<double>::quiet_NaN();
  }
  bool done() const { return done_; }

 private:
  double rise_, drop_;
  double v0_ = 0.0, t0_ = 0.0;
  Point min_, max_;
  bool rebounding_ = false, done_ = false;
};

}  // namespace uwx
