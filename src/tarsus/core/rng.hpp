#pragma once
// Portable, counter-based random numbers.
//
// A stream is identified by a key (seed plus up to three stream ids such as generation,
// individual, purpose) and a counter. Each draw hashes (key, counter) with a fixed
// 64-bit mixer (SplitMix64's finaliser applied over the words), so the same key gives the
// same sequence on every platform, compiler and standard library, and independent streams
// need no shared state: an evaluation on any thread draws exactly the numbers it would
// draw alone. Distributions are implemented here (not std::*_distribution, whose output
// differs between standard libraries).
#include <cstdint>
#include <initializer_list>

namespace tarsus {

class Rng {
 public:
  explicit Rng(std::uint64_t seed, std::uint64_t stream_a = 0, std::uint64_t stream_b = 0,
               std::uint64_t stream_c = 0);

  // A child stream: independent of this one and of children with other ids.
  Rng split(std::uint64_t id) const;

  std::uint64_t next_u64();
  // Uniform in [0, 1) with 53 random bits.
  double uniform01();
  // Uniform in [lo, hi).
  double uniform(double lo, double hi);
  // Uniform integer in [lo, hi] inclusive, without modulo bias.
  std::int64_t uniform_int(std::int64_t lo, std::int64_t hi);
  // True with probability p.
  bool bernoulli(double p);
  // Standard normal deviate (Marsaglia polar method; only +, *, log, sqrt).
  double normal();
  double normal(double mean, double sigma) { return mean + sigma * normal(); }

  std::uint64_t key() const { return key_; }
  std::uint64_t counter() const { return counter_; }

 private:
  Rng(std::uint64_t key, std::uint64_t counter, int /*tag*/) : key_(key), counter_(counter) {}
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// SplitMix64 finaliser: a bijective 64-bit mixer.
std::uint64_t mix64(std::uint64_t x);

}  // namespace tarsus
