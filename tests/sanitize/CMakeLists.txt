# Tests of the sanitizer build (-DICE_IMPACT_SANITIZE=ON, doc/running.md):
# small runs of the code paths that index most (contact search, erosion,
# repartitioning between ranks) under AddressSanitizer and
# UndefinedBehaviorSanitizer. A finding aborts the program, so the test fails.
deal_ii_pickup_tests()

# Open MPI, hwloc and PMIx keep allocations until exit that LeakSanitizer
# would report (they are not ours and not instrumented): suppressed by
# library, so that a leak in our code still fails the test.
set(_sanitizer_environment
  "ASAN_OPTIONS=abort_on_error=1:detect_leaks=1"
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
  "UBSAN_OPTIONS=print_stacktrace=1")
get_property(_tests DIRECTORY PROPERTY TESTS)
foreach(_test ${_tests})
  set_tests_properties(${_test} PROPERTIES LABELS sanitize ENVIRONMENT "${_sanitizer_environment}")
endforeach()
