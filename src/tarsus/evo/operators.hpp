#pragma once
// The GA's variation operators: small pure functions of (genome, Rng&, limits). Each
// returns what it did so the experiment store can record the operators applied.
//
// Limits are always respected (GenomeLimits):
//  - a removal at the minimum count and an addition at the maximum count do nothing
//    (the draw is still consumed, so later draws do not shift) and report "…:noop";
//  - two-point crossover swaps the segment [a, b) with a, b uniform in [0, n_short]
//    (n_short = spline count of the shorter parent). The swapped segments have equal
//    length, so each child keeps its own parent's spline count and is inside the limits
//    whenever its parent is; enforce_spline_count() repairs out-of-range input parents
//    defensively (drop trailing splines / append random ones).
#include <string>
#include <utility>

#include "tarsus/core/rng.hpp"
#include "tarsus/genome/genome.hpp"

namespace tarsus::evo {

// Two-point crossover (DESIGN §2). Child 1 = A[0,a) + B[a,b) + A[b,n_A),
// child 2 = B[0,a) + A[a,b) + B[b,n_B). Draws a then b (sorted afterwards).
struct CrossoverResult {
  Genome first, second;
  int point_a = 0, point_b = 0;  // a ≤ b
};
CrossoverResult two_point_crossover(const Genome& a, const Genome& b, Rng& rng);

// Gaussian mutation of control-point coordinates: each coordinate with probability
// `probability` gets + N(0, (sigma_fraction·range)²), clamped to [0, range]. Returns the
// number of coordinates changed.
int mutate_coordinates(Genome& g, double sigma_fraction, double probability,
                       const GenomeLimits& limits, Rng& rng);

// Re-initialises the thickness of one random spline (uniform integer in the limits; it may
// draw the same value). Returns "thickness".
std::string mutate_thickness(Genome& g, const GenomeLimits& limits, Rng& rng);

// Adds (½: a uniform random point inserted at a uniform position 0..m) or removes (½: a
// uniform position) one control point of one random spline. Returns "point+", "point-",
// or "point+:noop" / "point-:noop" at the limit.
std::string mutate_control_point(Genome& g, const GenomeLimits& limits, Rng& rng);

// Adds (½: random_spline() inserted at a uniform position 0..n) or removes (½) one spline.
// Returns "spline+", "spline-" or the ":noop" forms at the limit.
std::string mutate_spline_count(Genome& g, const GenomeLimits& limits, Rng& rng);

// Clamps the spline count into the limits (see the note at the top). Returns true if it
// changed the genome.
bool enforce_spline_count(Genome& g, const GenomeLimits& limits, Rng& rng);

}  // namespace tarsus::evo
