# The command-line tool. Each subcommand lives in its own cmd_<name>.cpp and registers
# itself (see command.hpp), so adding one touches no shared file.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(tarsus main.cpp command.cpp ${command_sources})
set(module_targets)
foreach(module core genome shape fea robot env sim evo run analysis)
  if(TARGET tarsus_${module})
    list(APPEND module_targets tarsus::${module})
  endif()
endforeach()
target_link_libraries(tarsus PRIVATE ${module_targets} CLI11::CLI11 nlohmann_json::nlohmann_json)
tarsus_target_settings(tarsus)
install(TARGETS tarsus RUNTIME DESTINATION bin)
