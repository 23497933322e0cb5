# The crushed-ice plugin: a shared library of its own, loaded at run time by
# 'set Additional shared libraries = .../libcrushed_ice.so'.
#
# In the IceImpact tree it is built with the program (cookbooks/CMakeLists.txt).
# A copy of this folder elsewhere builds against an IceImpact build with
#   cmake -DICE_IMPACT_DIR=/path/to/ice-impact -DICE_IMPACT_BUILD_DIR=/path/to/ice-impact/build .
#   make
if(NOT TARGET ice_impact)
  cmake_minimum_required(VERSION 3.13)
  include(${ICE_IMPACT_DIR}/cookbooks/outside_the_tree.cmake)
  project(crushed_ice CXX)
  ice_impact_import_library()
endif()

add_library(crushed_ice SHARED crushed_ice.cc)
target_link_libraries(crushed_ice ice_impact)
deal_ii_setup_target(crushed_ice)

# The cookbook's checks (in the IceImpact tree only): the strength of the
# loaded model against Mohr-Coulomb, and the error for a missing library.
if(TARGET ice-impact)
  add_executable(crushed_ice_strength crushed_ice_strength.cc)
  target_link_libraries(crushed_ice_strength ice_impact)
  deal_ii_setup_target(crushed_ice_strength)
  add_test(NAME cookbook_crushed_ice_strength
           COMMAND crushed_ice_strength $<TARGET_FILE:crushed_ice>)
  set_tests_properties(cookbook_crushed_ice_strength PROPERTIES LABELS cookbook TIMEOUT 120)
endif()
if(TARGET ice-impact)
  add_test(NAME cookbook_crushed_ice_run
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_run.sh $<TARGET_FILE:ice-impact>
                   $<TARGET_FILE:crushed_ice> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cookbook_crushed_ice_run PROPERTIES LABELS cookbook TIMEOUT 300
                       ENVIRONMENT "MPIEXEC_PREFLAGS=${_preflags}")
endif()
