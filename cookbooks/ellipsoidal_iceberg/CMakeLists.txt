# The half-ellipsoid shape plugin: a shared library of its own, loaded at run
# time by 'set Additional shared libraries = .../libellipsoid_shape.so'.
#
# In the IceImpact tree it is built with the program (cookbooks/CMakeLists.txt).
# A copy of this folder elsewhere builds against an IceImpact build with
#   cmake -DICE_IMPACT_DIR=/path/to/ice-impact -DICE_IMPACT_BUILD_DIR=/path/to/ice-impact/build .
#   make
if(NOT TARGET ice_impact)
  cmake_minimum_required(VERSION 3.13)
  find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
  deal_ii_initialize_cached_variables()
  project(ellipsoid_shape CXX)
  set(ICE_IMPACT_DIR "" CACHE PATH "IceImpact source folder")
  set(ICE_IMPACT_BUILD_DIR "" CACHE PATH "IceImpact build folder (holds libice_impact.so)")
  add_library(ice_impact SHARED IMPORTED)
  set_target_properties(ice_impact PROPERTIES
    IMPORTED_LOCATION ${ICE_IMPACT_BUILD_DIR}/libice_impact.so
    INTERFACE_INCLUDE_DIRECTORIES "${ICE_IMPACT_DIR}/include;${ICE_IMPACT_BUILD_DIR}/include")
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
