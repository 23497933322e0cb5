# The cookbook's check: the Gmsh hull panel and ice block to 0.12 s on 2 ranks.
add_test(NAME cookbook_own_hull
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_run.sh $<TARGET_FILE:ice-impact> ${CMAKE_SOURCE_DIR})
set_tests_properties(cookbook_own_hull PROPERTIES LABELS cookbook TIMEOUT 300
                     ENVIRONMENT "MPIEXEC_PREFLAGS=${_preflags}")
