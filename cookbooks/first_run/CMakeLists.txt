# The cookbook's check: the README's default run to 60 mm of crushing.
add_test(NAME cookbook_first_run
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_run.sh $<TARGET_FILE:ice-impact> ${CMAKE_SOURCE_DIR})
set_tests_properties(cookbook_first_run PROPERTIES LABELS cookbook TIMEOUT 300
                     ENVIRONMENT "MPIEXEC_PREFLAGS=${_preflags}")
