# libFuzzer harnesses over every parser, in their own configuration (clang, with
# AddressSanitizer and UndefinedBehaviorSanitizer); scripts/fuzz.sh builds and runs them.
set(harnesses
  scene_fuzzer:granlab_dem_scene
  continuum_scene_fuzzer:granlab_continuum
  csv_fuzzer:granlab_calibrate
  crack_list_fuzzer:granlab_lab
  law_fuzzer:granlab_core
  study_fuzzer:granlab_inverse)
foreach(entry ${harnesses})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 library)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${library} granlab_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
