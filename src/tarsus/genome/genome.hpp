#pragma once
// The genome: a variable-length list of thick Bezier splines in voxel coordinates
// (DESIGN §2). A value type; operators in evo/ copy and modify it.
#include <string>
#include <vector>

#include "tarsus/core/rng.hpp"
#include "tarsus/genome/bezier.hpp"
#include "tarsus/genome/limits.hpp"

namespace tarsus {

struct Spline {
  Bezier curve;       // control points in voxel units (see GenomeLimits)
  int thickness = 1;  // voxels: the swept radius is thickness/2 voxels around the curve

  bool operator==(const Spline& o) const;
};

struct Genome {
  std::vector<Spline> splines;

  bool operator==(const Genome& o) const { return splines == o.splines; }
};

// Throws InputError(source, field, problem) for the first limit the genome breaks
// (counts, thickness, coordinate ranges, non-finite values).
void validate(const Genome& g, const GenomeLimits& limits, const std::string& source = "genome");

// Uniform random genome within the limits (DESIGN §2: initial population uniform in the
// ranges): spline count, control-point count and thickness uniform integers, coordinates
// uniform reals. Consumes only rng.
Genome random_genome(Rng& rng, const GenomeLimits& limits = {});
// A random spline (used by random_genome and by the GA's add-spline mutation).
Spline random_spline(Rng& rng, const GenomeLimits& limits = {});

}  // namespace tarsus
