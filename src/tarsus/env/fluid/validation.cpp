#include "tarsus/env/fluid/validation.hpp"

#include <string>

#include "tarsus/core/error.hpp"
#include "tarsus/env/fluid/probes.hpp"

namespace tarsus::fluid {

std::vector<ValidationCase> fluid_validation_cases() {
  std::vector<ValidationCase> cases;
  cases.push_back({"fluid/submerged-box", "env", false, [] {
    const FluidParams p = fluid_preset("water");
    const SubmergedBoxResult r = submerged_box(p);
    const double rg = p.density_kg_per_m3 * p.gravity_mps2;
    return std::vector<ValidationResult>{
        make_relative_result("fluid/submerged-box/buoyancy", "force_z_n", r.force_z_n,
                             r.buoyancy_reference_n, 0.03, "Archimedes, ρ g V",
                             "40 mm cube, top 20 mm deep, d0 = 5 mm"),
        make_relative_result("fluid/hydrostatic/gradient", "dp_dz_pa_per_m",
                             r.pressure_gradient_pa_per_m, rg, 0.02, "hydrostatics, ρ g",
                             "layer means beside the box; max |p − ρgd|/(ρgH) = " +
                                 format_number(r.max_pressure_error))};
  }});
  cases.push_back({"fluid/resting-column", "env", true, [] {
    const FluidParams p = fluid_preset("water");
    const RestingColumnResult r = resting_column(p);
    const ValidationResult v = make_error_result(
        "fluid/hydrostatic/resting-column", "layer_pressure_rms_error", r.rms_pressure_error,
        0.02, "hydrostatics: weight of the water above per unit area (ρ g d)",
        "80 mm column, 60 mm deep, layer means over 0.2 s, relative to ρgH; max " +
            format_number(r.max_pressure_error));
    return std::vector<ValidationResult>{v};
  }});
  cases.push_back({"fluid/dam-break", "env", true, [] {
    // The reference's own column (a = 2.25 in) at the preset's spacing and, as a
    // resolution check, at half of it (23 and 46 particles over the column height).
    std::vector<ValidationResult> out;
    for (const double refine : {1.0, 2.0}) {
      FluidParams p = fluid_preset("water");
      p.spacing_m /= refine;
      const DamBreakResult r = dam_break(p);
      const ValidationResult v = make_error_result(
          "fluid/dam-break/a=2.25in,d0=" + format_number(p.spacing_m * 1e3) + "mm",
          "front_Z_max_rel_error_T>=1", dam_break_max_error(r, 1.0), 0.10,
          "Martin & Moyce 1952, a = 2.25 in series (REFERENCES.md, Water)",
          "max |Z − Z_MM|/Z_MM over samples 1 ≤ T ≤ 3.4, column a = 57.15 mm, " +
              std::to_string(r.particles) + " particles");
      out.push_back(v);
    }
    return out;
  }});
  cases.push_back({"fluid/plate-drag", "env", false, [] {
    const FluidParams p = fluid_preset("water");
    const PlateDragResult r = plate_drag(p);
    // The tank's blockage is corrected (Maskell 1963) before comparing with the free-stream
    // reference; the raw value and the face pressures are in the note.
    return std::vector<ValidationResult>{make_relative_result(
        "fluid/plate-drag/0.3mps", "drag_coefficient_free", r.drag_coefficient_free, 1.17,
        0.25, "square plate normal to flow, C_d ≈ 1.17 (REFERENCES.md, Water)",
        "40 mm plate, blockage " + format_number(r.blockage) + ", C_d in the tank " +
            format_number(r.drag_coefficient) + ", Re(model ν) = " +
            format_number(r.reynolds_model) + ", face p − ρgd: front " +
            format_number(r.front_pressure_pa) + " Pa, rear " +
            format_number(r.back_pressure_pa) + " Pa; drag from the fluid ahead " +
            format_number(r.front_force_n) + " N, behind " + format_number(r.rear_force_n) +
            " N, viscous " + format_number(r.viscous_force_n) + " N")};
  }});
  return cases;
}

}  // namespace tarsus::fluid
