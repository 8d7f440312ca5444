tarsus_add_module(env
  SOURCES registry.cpp probes.cpp validation.cpp preset_toml.cpp
          soil/soil_params.cpp soil/scm_terrain.cpp soil/soil_probes.cpp
          gravel/dem_world.cpp gravel/gravel_params.cpp gravel/gravel_bed.cpp
          gravel/gravel_environment.cpp gravel/probes.cpp gravel/validation.cpp
  DEPS tarsus::core tarsus::shape tomlplusplus::tomlplusplus)
# Gravel (DEM) kernels run OpenMP over particles.
if(TARSUS_WITH_OPENMP)
  target_link_libraries(tarsus_env PUBLIC OpenMP::OpenMP_CXX)
endif()
# Fluid (SPH) sources, kept in their own list (env/fluid/ is owned by the fluid engineer).
target_sources(tarsus_env PRIVATE
  fluid/fluid_params.cpp fluid/dfsph_solver.cpp fluid/particle_sampling.cpp fluid/tank.cpp
  fluid/fluid_environment.cpp fluid/probes.cpp fluid/validation.cpp)
