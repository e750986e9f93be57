# Ensembles on MPI ranks (tests/mpi/ensemble_test.py, Python's unittest): the same binary
# without mpirun and under `mpirun -np 1` and `-np 2` gives the same study and sweep files; a
# killed sweep resumes to the same table. Open MPI runs two ranks on fewer cores only with
# --oversubscribe, and as root only with --allow-run-as-root.
set(granlab_mpiexec_flags "--oversubscribe")
execute_process(COMMAND id -u OUTPUT_VARIABLE granlab_uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(granlab_uid STREQUAL "0")
  string(APPEND granlab_mpiexec_flags " --allow-run-as-root")
endif()
# Under the sanitizers, the slow unwinder: the leaks Open MPI keeps pass through its dlopen'd
# plug-ins, whose frames the fast one loses before the library functions tests/lsan.supp names.
set(granlab_mpi_sanitizer_env "")
if(GRANLAB_SANITIZE)
  set(granlab_mpi_sanitizer_env ";ASAN_OPTIONS=fast_unwind_on_malloc=0")
endif()
foreach(case Study.test_same_answer_log_and_json_without_mpirun_and_on_one_and_two_ranks
             Sweep.test_same_table_without_mpirun_and_on_one_and_two_ranks_with_a_failed_row
             Sweep.test_killed_sweep_resumes_to_the_same_table)
  string(REGEX REPLACE "\\.test_" "." name "MPI.${case}")
  add_test(NAME ${name} COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/ensemble_test.py ${case})
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 900
    ENVIRONMENT "GRANLAB_BINARY=$<TARGET_FILE:granlab>;MPIEXEC=${MPIEXEC_EXECUTABLE};MPIEXEC_FLAGS=${granlab_mpiexec_flags}${granlab_mpi_sanitizer_env}")
endforeach()
