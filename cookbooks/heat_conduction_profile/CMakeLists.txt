# The heat-conduction temperature profile: a shared library of its own,
# loaded at run time by 'set Additional shared libraries = .../libheat_conduction.so'.
#
# In the IceImpact tree it is built with the program (cookbooks/CMakeLists.txt).
# A copy of this folder elsewhere builds against an IceImpact build with
#   cmake -DICE_IMPACT_DIR=/path/to/ice-impact -DICE_IMPACT_BUILD_DIR=/path/to/ice-impact/build .
#   make
if(NOT TARGET ice_impact)
  cmake_minimum_required(VERSION 3.13)
  include(${ICE_IMPACT_DIR}/cookbooks/outside_the_tree.cmake)
  project(heat_conduction CXX)
  ice_impact_import_library()
endif()

add_library(heat_conduction SHARED heat_conduction.cc)
target_link_libraries(heat_conduction ice_impact)
deal_ii_setup_target(heat_conduction)

# The cookbook's check (in the IceImpact tree only), on 1 and 2 MPI ranks.
if(TARGET ice-impact)
  add_executable(conduction_check conduction_check.cc)
  target_link_libraries(conduction_check ice_impact)
  deal_ii_setup_target(conduction_check)
  foreach(_n 1 2)
    add_test(NAME cookbook_heat_conduction.mpirun=${_n}
             COMMAND mpirun ${ICE_IMPACT_MPIEXEC_LIST} -n ${_n} $<TARGET_FILE:conduction_check>
                     $<TARGET_FILE:heat_conduction>)
    set_tests_properties(cookbook_heat_conduction.mpirun=${_n} PROPERTIES LABELS cookbook TIMEOUT 120)
  endforeach()
endif()
if(TARGET ice-impact)
  add_test(NAME cookbook_heat_conduction_run
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_run.sh $<TARGET_FILE:ice-impact>
                   $<TARGET_FILE:heat_conduction> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cookbook_heat_conduction_run PROPERTIES LABELS cookbook TIMEOUT 300
                       ENVIRONMENT "MPIEXEC_PREFLAGS=${_preflags}")
endif()
