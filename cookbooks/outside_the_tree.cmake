# For a cookbook plugin built outside the IceImpact tree, against an
# IceImpact build. Its CMakeLists.txt does
#
#   cmake_minimum_required(VERSION 3.13)
#   include(${ICE_IMPACT_DIR}/cookbooks/outside_the_tree.cmake)  # before project():
#   project(my_plugin CXX)                                       # deal.II sets the compiler
#   ice_impact_import_library()                                  # target 'ice_impact'
#
# and is configured with
#   cmake -DICE_IMPACT_DIR=/path/to/ice-impact -DICE_IMPACT_BUILD_DIR=/path/to/ice-impact/build .
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()
set(ICE_IMPACT_BUILD_DIR "" CACHE PATH "IceImpact build folder (holds libice_impact.so)")
if(NOT EXISTS "${ICE_IMPACT_BUILD_DIR}/libice_impact.so")
  message(FATAL_ERROR "ICE_IMPACT_BUILD_DIR = '${ICE_IMPACT_BUILD_DIR}' holds no libice_impact.so: "
                      "pass -DICE_IMPACT_BUILD_DIR=/path/to/ice-impact/build")
endif()

macro(ice_impact_import_library)
  add_library(ice_impact SHARED IMPORTED)
  set_target_properties(ice_impact PROPERTIES
    IMPORTED_LOCATION ${ICE_IMPACT_BUILD_DIR}/libice_impact.so
    INTERFACE_INCLUDE_DIRECTORIES "${ICE_IMPACT_DIR}/include;${ICE_IMPACT_BUILD_DIR}/include")
endmacro()
