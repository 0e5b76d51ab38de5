#pragma once
// Task score functions c_j(t): the reward of starting task j at time t
// (seed eq. 2.1-2.2). The default is docs/spec.md §2's time-discounted reward
// value * exp(-discount * (t - start)); an instance may give a task any of
// the kinds below in an optional "score" object (docs/formats.md, docs/timing.md).
//
// Only the shape lives here (a value type of the model, validated by the
// Problem constructor); evaluation is reward_at() in problem.hpp, and the
// maximisation over a window is timing/.

#include <vector>

namespace teamtask {

/// One peak of a `revisit` score: the reward is highest at `time` and falls
/// off over `width` seconds (Gaussian: standard deviation; triangular: zero
/// at time +- width), scaled by `weight`.
struct ScorePeak {
  double time = 0.0;
  double width = 1.0;   ///< > 0
  double weight = 1.0;  ///< >= 0
  friend bool operator==(const ScorePeak&, const ScorePeak&) = default;
};

/// A breakpoint (t, r) of a `piecewise` score.
struct ScorePoint {
  double t = 0.0;
  double r = 0.0;  ///< reward, >= 0
  friend bool operator==(const ScorePoint&, const ScorePoint&) = default;
};

struct ScoreFunction {
  enum class Kind {
    exponential,  ///< value * exp(-discount * (t - start)) (docs/spec.md §2; the default)
    linear,       ///< max(0, value - slope * (t - start)); slope may be negative (reward grows)
    revisit,      ///< value * sum_k weight_k * shape((t - time_k) / width_k): the seed's re-visit tasks
    piecewise,    ///< linear interpolation through `points`, constant beyond the first and last
  };
  enum class Shape {
    gaussian,    ///< shape(x) = exp(-x^2 / 2)
    triangular,  ///< shape(x) = max(0, 1 - |x|)
  };

  Kind kind = Kind::exponential;
  double slope = 0.0;                ///< linear: reward lost per second
  Shape shape = Shape::gaussian;     ///< revisit
  std::vector<ScorePeak> peaks;      ///< revisit: at least one
  std::vector<ScorePoint> points;    ///< piecewise: at least one, t strictly increasing

  bool is_default() const { return kind == Kind::exponential; }
  /// Equal as written (unused members of the kind included).
  friend bool operator==(const ScoreFunction&, const ScoreFunction&) = default;
};

/// Linear interpolation through `points` (t strictly increasing, at least
/// one), constant beyond both ends: the `piecewise` reward.
double interpolate(const std::vector<ScorePoint>& points, double t);

const char* to_string(ScoreFunction::Kind kind);
const char* to_string(ScoreFunction::Shape shape);

}  // namespace teamtask
