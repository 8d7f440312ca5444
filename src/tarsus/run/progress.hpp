#pragma once
// Progress of a run on stderr: on a terminal a one-line bar redrawn in place
// ("[#####.....] gen 12/100  best 3.21  ETA 1m20s"), otherwise one plain line per
// generation, so logs stay readable.
#include <ostream>
#include <string>

#include "tarsus/run/runner.hpp"

namespace tarsus::run {

class ProgressPrinter {
 public:
  ProgressPrinter(std::ostream& out, bool terminal, std::string label = {});
  void operator()(const GenerationReport& rep, int total_generations);
  void finish();  // ends the bar's line on a terminal

 private:
  std::ostream& out_;
  bool terminal_;
  std::string label_;
  double wall_sum_s_ = 0.0;  // wall time of the generations reported so far
  int reports_ = 0;
  long evaluations_ = 0;  // their evaluations, and of those the ones computed in wall_sum_s_
  long computed_ = 0;
  bool drawn_ = false;
};

// "1h02m", "3m20s", "12s".
std::string format_duration(double seconds);

}  // namespace tarsus::run
