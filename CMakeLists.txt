# IceImpact: explicit finite element code for ship-iceberg collision.
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()

project(IceImpact VERSION 0.1.0 LANGUAGES CXX)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(ICE_IMPACT_NATIVE "Compile the element kernels for this CPU (-march=native)" ON)

# AddressSanitizer + UndefinedBehaviorSanitizer for our code (doc/running.md,
# "Sanitizer build"): configure in a build directory of its own, then
# 'ctest -L sanitize'. Any finding aborts the run (no recovery), so that a
# test fails on it. deal.II, p4est and Open MPI come uninstrumented from the
# distribution: errors inside them are not seen, and their leaks at exit are
# suppressed (tests/sanitize/lsan.supp).
option(ICE_IMPACT_SANITIZE "Build with -fsanitize=address,undefined (own build directory)" OFF)
if(ICE_IMPACT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Plots are drawn by python3 + matplotlib. The first interpreter on PATH may
# not see the distribution's matplotlib (e.g. a pyenv shim), so try the
# candidates in turn and keep the first one that can import it.
find_package(Python3 COMPONENTS Interpreter)
set(ICE_IMPACT_PYTHON "" CACHE STRING "Python interpreter with matplotlib used for plots")
if(NOT ICE_IMPACT_PYTHON)
  foreach(_candidate ${Python3_EXECUTABLE} /usr/bin/python3 python3)
    execute_process(COMMAND ${_candidate} -c "import matplotlib, numpy"
                    RESULT_VARIABLE _status OUTPUT_QUIET ERROR_QUIET)
    if(_status EQUAL 0)
      set(ICE_IMPACT_PYTHON ${_candidate} CACHE STRING
          "Python interpreter with matplotlib used for plots" FORCE)
      break()
    endif()
  endforeach()
endif()
if(ICE_IMPACT_PYTHON)
  message(STATUS "IceImpact plots use ${ICE_IMPACT_PYTHON}")
else()
  message(WARNING "No python3 with matplotlib and numpy found: runs will write CSV but no PNG plots.")
endif()

configure_file(${CMAKE_SOURCE_DIR}/include/ice_impact/config.h.in
               ${CMAKE_BINARY_DIR}/include/ice_impact/config.h)

file(GLOB_RECURSE ICE_IMPACT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/*.cc)
add_library(ice_impact SHARED ${ICE_IMPACT_SOURCES})
target_include_directories(ice_impact PUBLIC
  ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/include)
if(ICE_IMPACT_NATIVE)
  target_compile_options(ice_impact PRIVATE -march=native)
endif()
# GCC 12 warns about its own AVX-512 sqrt intrinsic (_mm512_undefined_pd,
# GCC bug 105593) where the vectorised kernel takes square roots.
set_source_files_properties(${CMAKE_SOURCE_DIR}/source/solver/element_kernel.cc
  PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
# The explicit loop lives in the library: optimise it fully in Release.
target_compile_options(ice_impact PRIVATE $<$<CONFIG:Release>:-O3>)
deal_ii_setup_target(ice_impact)
# dlopen() of the 'Additional shared libraries' plugins.
target_link_libraries(ice_impact ${CMAKE_DL_LIBS})

foreach(_app ice-impact ice-impact-material)
  string(REPLACE "-" "_" _source ${_app})
  add_executable(${_app} ${CMAKE_SOURCE_DIR}/apps/${_source}.cc)
  target_link_libraries(${_app} ice_impact)
  deal_ii_setup_target(${_app})
endforeach()

add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
add_subdirectory(cookbooks)
