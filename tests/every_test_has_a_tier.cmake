# Fails when a test carries none of the three tier labels (tests/README.md), naming it:
# run as cmake -DCTEST=<ctest> -DBUILD_DIR=<build> -P every_test_has_a_tier.cmake.
execute_process(COMMAND "${CTEST}" -N -LE "^(unit|verification|regression)$"
                WORKING_DIRECTORY "${BUILD_DIR}" OUTPUT_VARIABLE listing RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ctest -N failed (${rc}):\n${listing}")
endif()
if(NOT listing MATCHES "Total Tests: 0")
  message(FATAL_ERROR "tests without a tier label (unit, verification or regression); "
                      "give their program a granlab_test_tiers() call:\n${listing}")
endif()
