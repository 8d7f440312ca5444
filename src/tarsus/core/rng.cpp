#include "tarsus/core/rng.hpp"

#include <cmath>

namespace tarsus {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

namespace {
std::uint64_t absorb(std::uint64_t h, std::uint64_t word) {
  return mix64(h ^ mix64(word + 0x632BE59BD9B4E019ULL));
}
}  // namespace

Rng::Rng(std::uint64_t seed, std::uint64_t stream_a, std::uint64_t stream_b,
         std::uint64_t stream_c) {
  std::uint64_t h = mix64(seed ^ 0x7461727375730000ULL);  // "tarsus"
  h = absorb(h, stream_a);
  h = absorb(h, stream_b);
  h = absorb(h, stream_c);
  key_ = h;
}

Rng Rng::split(std::uint64_t id) const { return Rng(absorb(key_ ^ 0xA5A5A5A5ULL, id), 0, 0); }

std::uint64_t Rng::next_u64() {
  // Counter mode: output = mix(mix(key + counter)). Two rounds decorrelate nearby counters.
  const std::uint64_t c = counter_++;
  return mix64(mix64(key_ + c * 0xD1B54A32D192ED03ULL) ^ key_);
}

double Rng::uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

std::int64_t Rng::uniform_int(std::int64_t lo, std::int64_t hi) {
  if (hi <= lo) return lo;
  const std::uint64_t range = static_cast<std::uint64_t>(hi - lo) + 1ULL;
  if (range == 0) return static_cast<std::int64_t>(next_u64());  // full 64-bit range
  // Rejection sampling: accept only draws below the largest multiple of range.
  const std::uint64_t limit = UINT64_MAX - (UINT64_MAX % range) - 1;
  std::uint64_t x = next_u64();
  while (x > limit) x = next_u64();
  return lo + static_cast<std::int64_t>(x % range);
}

bool Rng::bernoulli(double p) { return uniform01() < p; }

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform01() - 1.0;
    v = 2.0 * uniform01() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

}  // namespace tarsus
