# The half-ellipsoid shape plugin: a shared library of its own, loaded at run
# time by 'set Additional shared libraries = .../libellipsoid_shape.so'.
#
# In the IceImpact tree it is built with the program (cookbooks/CMakeLists.txt).
# A copy of this folder elsewhere builds against an IceImpact build with
#   cmake -DICE_IMPACT_DIR=/path/to/ice-impact -DICE_IMPACT_BUILD_DIR=/path/to/ice-impact/build .
#   make
if(NOT TARGET ice_impact)
  cmake_minimum_required(VERSION 3.13)
  include(${ICE_IMPACT_DIR}/cookbooks/outside_the_tree.cmake)
  project(ellipsoid_shape CXX)
  ice_impact_import_library()
endif()

add_library(ellipsoid_shape SHARED ellipsoid.cc)
target_link_libraries(ellipsoid_shape ice_impact)
deal_ii_setup_target(ellipsoid_shape)

# The cookbook's check (in the IceImpact tree only), on 1 and 2 MPI ranks.
if(TARGET ice-impact)
  add_executable(ellipsoid_depth ellipsoid_depth.cc)
  target_link_libraries(ellipsoid_depth ice_impact)
  deal_ii_setup_target(ellipsoid_depth)
  foreach(_n 1 2)
    add_test(NAME cookbook_ellipsoid_depth.mpirun=${_n}
             COMMAND mpirun ${ICE_IMPACT_MPIEXEC_LIST} -n ${_n} $<TARGET_FILE:ellipsoid_depth>
                     $<TARGET_FILE:ellipsoid_shape>)
    set_tests_properties(cookbook_ellipsoid_depth.mpirun=${_n} PROPERTIES LABELS cookbook TIMEOUT 120)
  endforeach()
endif()
