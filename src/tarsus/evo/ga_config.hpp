#pragma once
// Every number of the genetic algorithm (DESIGN §2), with the study's values as defaults.
// Read from the [ga] and [genome] sections of a run's TOML config (run/run_config.hpp).
#include "tarsus/genome/limits.hpp"

namespace tarsus::evo {

struct GaConfig {
  int population = 20;   // μ
  int children = 20;     // λ per generation
  int generations = 100;  // generations of children after the initial population
  int tournament_size = 4;
  double crossover_probability = 1.0;  // the study always recombines
  // Gaussian mutation: each control-point coordinate is perturbed with this probability
  // (study: every coordinate) by N(0, σ²), σ = sigma_fraction × the coordinate's range,
  // then clamped to the range.
  double coordinate_mutation_probability = 1.0;
  double mutation_sigma_fraction = 0.10;
  // Structural mutations, each tested with its own uniform draw.
  double p_thickness = 0.2;      // re-initialise one random spline's thickness
  double p_control_point = 0.2;  // add (½) or remove (½) a control point of a random spline
  double p_spline = 0.1;         // add (½) or remove (½) a whole random spline
  GenomeLimits limits{};
};

}  // namespace tarsus::evo
