# Benchmarks print timings; they are not tests (DEVELOPERS.md). Build with
# `cmake --build build --target benchmarks` and run the executables.
add_executable(material-point-benchmark EXCLUDE_FROM_ALL material_point_benchmark.cc)
target_link_libraries(material-point-benchmark ice_impact)
deal_ii_setup_target(material-point-benchmark)
if(ICE_IMPACT_NATIVE)
  target_compile_options(material-point-benchmark PRIVATE -march=native)
endif()


add_executable(collision-benchmark EXCLUDE_FROM_ALL collision_benchmark.cc)
target_link_libraries(collision-benchmark ice_impact)
deal_ii_setup_target(collision-benchmark)

add_executable(solid-shell-benchmark EXCLUDE_FROM_ALL solid_shell_benchmark.cc)
target_link_libraries(solid-shell-benchmark ice_impact)
deal_ii_setup_target(solid-shell-benchmark)

# The roof of the kernel's roofline: one core's memory bandwidth (STREAM).
add_executable(memory-bandwidth EXCLUDE_FROM_ALL memory_bandwidth.cc)
target_compile_options(memory-bandwidth PRIVATE -O3)
if(ICE_IMPACT_NATIVE)
  target_compile_options(memory-bandwidth PRIVATE -march=native)
endif()

add_custom_target(benchmarks DEPENDS material-point-benchmark collision-benchmark
                                     solid-shell-benchmark memory-bandwidth)

# Study tool of doc/ice_model.md ("Temperature-gradient cube: tensile erosion").
add_executable(gradient-cube-study EXCLUDE_FROM_ALL gradient_cube_study.cc)
target_link_libraries(gradient-cube-study ice_impact)
deal_ii_setup_target(gradient-cube-study)

# Study tool of doc/formulation.md ("Small spinning fragments").
add_executable(spinning-fragment-study EXCLUDE_FROM_ALL spinning_fragment_study.cc)
target_link_libraries(spinning-fragment-study ice_impact)
deal_ii_setup_target(spinning-fragment-study)
