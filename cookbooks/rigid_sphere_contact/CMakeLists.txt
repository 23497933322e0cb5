# The rigid-sphere contact interface: a shared library of its own, loaded at
# run time by 'set Additional shared libraries = .../librigid_sphere.so'.
#
# In the IceImpact tree it is built with the program (cookbooks/CMakeLists.txt).
# A copy of this folder elsewhere builds against an IceImpact build with
#   cmake -DICE_IMPACT_DIR=/path/to/ice-impact -DICE_IMPACT_BUILD_DIR=/path/to/ice-impact/build .
#   make
if(NOT TARGET ice_impact)
  cmake_minimum_required(VERSION 3.13)
  include(${ICE_IMPACT_DIR}/cookbooks/outside_the_tree.cmake)
  project(rigid_sphere CXX)
  ice_impact_import_library()
endif()

add_library(rigid_sphere SHARED rigid_sphere.cc)
target_link_libraries(rigid_sphere ice_impact)
deal_ii_setup_target(rigid_sphere)

# The cookbook's checks (in the IceImpact tree only): Hertz on 1 and 2 MPI
# ranks, and the cookbook's run.
if(TARGET ice-impact)
  add_executable(sphere_hertz sphere_hertz.cc)
  target_link_libraries(sphere_hertz ice_impact)
  deal_ii_setup_target(sphere_hertz)
  foreach(_n 1 2)
    add_test(NAME cookbook_rigid_sphere_hertz.mpirun=${_n}
             COMMAND mpirun ${ICE_IMPACT_MPIEXEC_LIST} -n ${_n} $<TARGET_FILE:sphere_hertz>
                     $<TARGET_FILE:rigid_sphere>)
    set_tests_properties(cookbook_rigid_sphere_hertz.mpirun=${_n} PROPERTIES LABELS cookbook TIMEOUT 300)
  endforeach()
endif()
if(TARGET ice-impact)
  add_test(NAME cookbook_rigid_sphere_run
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_run.sh $<TARGET_FILE:ice-impact>
                   $<TARGET_FILE:rigid_sphere> ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cookbook_rigid_sphere_run PROPERTIES LABELS cookbook TIMEOUT 300
                       ENVIRONMENT "MPIEXEC_PREFLAGS=${_preflags}")
endif()
