# Tests follow deal.II's testsuite conventions: <name>.cc (or <name>.prm, run
# by ice-impact) with <name>.output, or <name>.mpirun=N.output for N MPI
# ranks. Each program also checks an independent reference itself.
set(TEST_LIBRARIES ice_impact)
set(TEST_TARGET ice-impact)
set(TEST_TIME_LIMIT 900)

# Open MPI refuses to start as root unless told; allow more ranks than cores.
execute_process(COMMAND id -u OUTPUT_VARIABLE _uid OUTPUT_STRIP_TRAILING_WHITESPACE)
if(_uid STREQUAL "0")
  set(DEAL_II_MPIEXEC_PREFLAGS --allow-run-as-root --oversubscribe)
else()
  set(DEAL_II_MPIEXEC_PREFLAGS --oversubscribe)
endif()

# Tests that read scenario files from prm/.
add_compile_definitions(ICE_IMPACT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

deal_ii_pickup_tests()

# The variants of one test (tests/<name>.release, .mpirun=1, .mpirun=2) build
# and run one executable: under 'ctest -j' two of them could link it while
# the other starts it ("Text file busy"). A lock per test name keeps them
# apart; different tests still run side by side.
get_property(_picked_up DIRECTORY PROPERTY TESTS)
foreach(_test ${_picked_up})
  if(_test MATCHES "^tests/([^.]+)(\\.mpirun=[0-9]+)?\\.(release|debug)$")
    set_tests_properties(${_test} PROPERTIES RESOURCE_LOCK "test_${CMAKE_MATCH_1}")
  endif()
endforeach()

# Reproductions of the paper that take minutes: 'ctest -L long' runs them,
# the quick-start test command leaves them out.
foreach(_test tests/validation_sphere_constant.mpirun=2.release)
  if(TEST ${_test})
    set_tests_properties(${_test} PROPERTIES LABELS long)
  endif()
endforeach()

# A run killed with SIGKILL and resumed from its checkpoint (a script: it
# launches ice-impact as a separate process and kills it).
add_test(NAME restart_after_sigkill
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/restart_after_sigkill.sh $<TARGET_FILE:ice-impact>)
set_tests_properties(restart_after_sigkill PROPERTIES TIMEOUT 300)

# A run stopped by SIGTERM at an arbitrary step and resumed, and a run
# resumed from a checkpoint at a chosen step before removals that move
# nodes to new owners, on 1 and 2 ranks, with self-contact, two-surface
# contact and a pressure load: each resumed time history must equal the
# uninterrupted one bit for bit (doc/running.md, "Checkpoint and restart").
foreach(_n 1 2)
  add_test(NAME restart_after_sigterm.mpirun=${_n}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/restart_after_sigterm.sh $<TARGET_FILE:ice-impact>
                   mpirun ${DEAL_II_MPIEXEC_PREFLAGS} -n ${_n})
  set_tests_properties(restart_after_sigterm.mpirun=${_n} PROPERTIES TIMEOUT 300)
endforeach()

# The sanitizer build's own tests ('ctest -L sanitize'), only there.
if(ICE_IMPACT_SANITIZE)
  add_subdirectory(sanitize)
endif()

# The FPSO study runner end to end on one shortened case (a script: it runs
# scripts/fpso_study.py, which launches ice-impact).
if(ICE_IMPACT_PYTHON)
  set(_python ${ICE_IMPACT_PYTHON})
else()
  set(_python ${Python3_EXECUTABLE})
endif()
add_test(NAME fpso_study_runner
         COMMAND ${_python} ${CMAKE_CURRENT_SOURCE_DIR}/fpso_study_runner.py
                 $<TARGET_FILE:ice-impact> ${CMAKE_SOURCE_DIR})
set_tests_properties(fpso_study_runner PROPERTIES TIMEOUT 600 LABELS cookbook)
