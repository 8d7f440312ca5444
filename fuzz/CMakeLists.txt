# libFuzzer targets: configure with clang, e.g.
#   CXX=clang++ cmake -B build-fuzz -DTARSUS_FUZZ=ON -DTARSUS_BUILD_TESTS=OFF -DTARSUS_BUILD_BENCH=OFF
#   cmake --build build-fuzz --target fuzz_genome_json
# A target fuzz_<module>_<what>.cpp links only tarsus::<module> (and what that pulls in),
# so a fuzzer builds even while unrelated modules do not compile under clang.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TARSUS_FUZZ needs clang (libFuzzer): CXX=clang++")
endif()
set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer)
# Instrument the libraries too: coverage feedback from the parser lives there.
foreach(module core genome shape fea robot env sim evo run analysis)
  if(TARGET tarsus_${module})
    target_compile_options(tarsus_${module} PRIVATE ${fuzz_flags})
  endif()
endforeach()
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "^fuzz_([a-z]+)_.*$" "\\1" module ${stem})
  if(NOT TARGET tarsus_${module})
    message(WARNING "${stem}: no module tarsus_${module}; skipped")
    continue()
  endif()
  add_executable(${stem} ${src})
  target_link_libraries(${stem} PRIVATE tarsus::${module})
  tarsus_target_settings(${stem})
  target_compile_options(${stem} PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(${stem} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
