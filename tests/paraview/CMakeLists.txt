# ParaView itself opens granlab's frames (open_run.py under pvbatch, headless). scripts/setup.sh
# installs ParaView (paraview, python3-paraview) unless GRANLAB_NO_PARAVIEW is set; without
# pvbatch the test is not registered, and configuring says so.
find_program(GRANLAB_PVBATCH pvbatch)
if(GRANLAB_PVBATCH)
  add_test(NAME ParaView.OpensDemAndContinuumFramesWithTheirCounts
    COMMAND ${GRANLAB_PVBATCH} --force-offscreen-rendering ${CMAKE_CURRENT_SOURCE_DIR}/open_run.py
            $<TARGET_FILE:granlab> ${CMAKE_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(ParaView.OpensDemAndContinuumFramesWithTheirCounts PROPERTIES LABELS verification TIMEOUT 300)
else()
  message(STATUS "pvbatch not found: the ParaView test is skipped (install paraview python3-paraview to run it)")
endif()
