#pragma once
// Real, cheap objectives for the run/ tests (computed from the genome's sampled curves;
// no physics): the mean squared distance of curve samples from the grid's centre line.
#include <atomic>
#include <stdexcept>

#include "tarsus/run/objective.hpp"

namespace tarsus::run::testing {

inline double centre_line_distance(const Genome& g) {
  double sum = 0.0;
  int n = 0;
  for (const auto& s : g.splines)
    for (int i = 0; i <= 16; ++i) {
      const Vec3 p = s.curve.evaluate(i / 16.0);
      sum += (p.x() - 8.0) * (p.x() - 8.0) + (p.z() - 8.0) * (p.z() - 8.0);
      ++n;
    }
  return sum / n;
}

class CurveObjective : public Objective {
 public:
  explicit CurveObjective(std::atomic<int>* calls = nullptr) : calls_(calls) {}
  EvaluationRecord evaluate(const Genome& g, const EvalContext&) const override {
    if (calls_) ++*calls_;
    EvaluationRecord r;
    r.fitness = centre_line_distance(g);
    r.voxel_count = static_cast<int>(g.splines.size());
    // Rejects a deterministic fraction so rejection paths run too.
    if (g.splines.front().thickness == 3 && g.splines.back().thickness == 3) {
      r.status = EvalStatus::kRejected;
      r.reject_kind = "test";
      r.reject_reason = "first and last splines both thickness 3";
    }
    return r;
  }
  bool thread_safe() const override { return true; }

 private:
  std::atomic<int>* calls_;
};

class ThrowingObjective : public Objective {
 public:
  EvaluationRecord evaluate(const Genome& g, const EvalContext&) const override {
    if (g.splines.size() % 2 == 0) throw std::runtime_error("boom: even spline count");
    EvaluationRecord r;
    r.fitness = g.splines.size() == 7 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
    return r;
  }
};

}  // namespace tarsus::run::testing
