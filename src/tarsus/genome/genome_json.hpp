#pragma once
// JSON form of a genome (schema in docs/genome-format.md):
//   {"version": 1,
//    "splines": [{"thickness": 2, "control_points": [[x, y, z], ...]}, ...]}
// Coordinates in voxel units (x, z in [0,16], y in [0,32]).
#include <string>

#include "tarsus/genome/genome.hpp"

namespace tarsus {

inline constexpr int kGenomeFormatVersion = 1;

// Parses and validates. Any problem (syntax, trailing garbage, empty input, wrong types,
// missing or unknown fields, NaN/inf, counts or values out of range, wrong version) throws
// InputError naming `source`, the field path (e.g. "splines[3].control_points[1][2]"),
// the value and the allowed range.
Genome genome_from_json(const std::string& text, const std::string& source = "genome",
                        const GenomeLimits& limits = {});

// Serialises with full round-trip precision; genome_from_json(genome_to_json(g)) == g.
// indent < 0 gives one line (the canonical form used as a cache key).
std::string genome_to_json(const Genome& g, int indent = 2);

}  // namespace tarsus
