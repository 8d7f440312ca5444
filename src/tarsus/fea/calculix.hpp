#pragma once
// CalculiX (ccx) input deck of a voxel model, and a reader for ccx's .dat node output, so
// the solver can be compared with an independent one on the identical mesh and loads.
#include <map>
#include <string>

#include <Eigen/Core>

#include "tarsus/core/vec.hpp"
#include "tarsus/fea/material.hpp"
#include "tarsus/fea/voxel_mesh.hpp"

namespace tarsus::fea {

// A complete .inp: *NODE (id = node index + 1, metres), *ELEMENT TYPE=C3D8, *BOUNDARY on the
// fixed nodes, *MATERIAL (*ELASTIC, *DENSITY), *SOLID SECTION, *STEP *STATIC with one *CLOAD
// line per nonzero nodal force component, *NODE FILE U, *EL FILE S and *NODE PRINT U (the
// displacements in the .dat file, read by parse_ccx_displacements).
std::string calculix_deck(const VoxelMesh& mesh, const Eigen::VectorXd& force_n,
                          const Material& material, const std::string& title);

// Node id (1-based, as in the deck) → displacement, from the "displacements (vx,vy,vz)"
// block of a ccx .dat file. Throws std::runtime_error when the block is missing.
std::map<int, Vec3> parse_ccx_displacements(const std::string& dat_text);

}  // namespace tarsus::fea

namespace tarsus::fea {

// True when the `ccx` binary is on PATH.
bool calculix_available();

// Writes `deck` as <dir>/<job>.inp, runs `ccx -i <job>` in dir and returns the parsed .dat
// displacements. Throws std::runtime_error (with ccx's exit status) on failure.
std::map<int, Vec3> run_calculix(const std::string& deck, const std::string& dir,
                                 const std::string& job = "tarsus_fea");

}  // namespace tarsus::fea
