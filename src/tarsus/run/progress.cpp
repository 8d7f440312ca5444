#include "tarsus/run/progress.hpp"

#include <cmath>
#include <cstdio>

namespace tarsus::run {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

ProgressPrinter::ProgressPrinter(std::ostream& out, bool terminal, std::string label)
    : out_(out), terminal_(terminal), label_(std::move(label)) {}

void ProgressPrinter::operator()(const GenerationReport& rep, int total) {
  const int g = rep.stats.generation;
  // ETA from the generations' own wall times: the wall time per evaluation computed in
  // them × the evaluations a generation has (its mean so far) × the generations left, which
  // is the mean generation time × what is left unless a generation was resumed. Timing
  // from the first report instead left out the first generation this process computed, so
  // a resumed run (whose first report comes after an hour of gravel) said "eta 0s"; and the
  // mean generation time alone counted the resumed generation, whose evaluations taken back
  // from the store cost no time now, as a short one (gravel: "1h24m" where 4 h were left).
  wall_sum_s_ += rep.wall_s;
  ++reports_;
  evaluations_ += rep.evaluations;
  computed_ += rep.evaluations - rep.resumed_evaluations;
  double eta = NAN;
  if (wall_sum_s_ > 0.0 && computed_ > 0)
    eta = wall_sum_s_ / static_cast<double>(computed_) *
          (static_cast<double>(evaluations_) / reports_) * (total - g);
  else if (wall_sum_s_ > 0.0 && evaluations_ == 0)  // every individual from the cache
    eta = wall_sum_s_ / reports_ * (total - g);
  char best[32];
  if (std::isfinite(rep.stats.best))
    std::snprintf(best, sizeof best, "%.6g", rep.stats.best);
  else
    std::snprintf(best, sizeof best, "none valid");
  const std::string prefix = label_.empty() ? "" : label_ + " ";
  if (terminal_) {
    const int width = 30;
    const int filled = total > 0 ? width * g / total : width;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    out_ << "\r" << prefix << "[" << bar << "] gen " << g << "/" << total << "  best " << best
         << "  ETA " << format_duration(eta) << "   " << std::flush;
    drawn_ = true;
  } else {
    char mean[32];
    std::snprintf(mean, sizeof mean, "%.6g", rep.stats.mean);
    out_ << prefix << "generation " << g << "/" << total << " best " << best << " mean " << mean
         << " valid " << rep.stats.n_valid << " evaluated " << rep.evaluations << " cached "
         << rep.cache_hits << " eta " << format_duration(eta) << "\n" << std::flush;
  }
}

void ProgressPrinter::finish() {
  if (terminal_ && drawn_) out_ << "\n" << std::flush;
  drawn_ = false;
}

}  // namespace tarsus::run
