# Cookbooks that bring their own code (plugins) and checks: built with the
# program, their tests labelled 'cookbook' (ctest -L cookbook).

# Open MPI refuses to start as root unless told; allow more ranks than cores.
# One string for the shell scripts' MPIEXEC_PREFLAGS, one list for mpirun.
execute_process(COMMAND id -u OUTPUT_VARIABLE _uid OUTPUT_STRIP_TRAILING_WHITESPACE)
set(ICE_IMPACT_MPIEXEC_LIST --oversubscribe)
if(_uid STREQUAL "0")
  set(ICE_IMPACT_MPIEXEC_LIST --allow-run-as-root --oversubscribe)
endif()
string(REPLACE ";" " " _preflags "${ICE_IMPACT_MPIEXEC_LIST}")
add_subdirectory(first_run)
add_subdirectory(crushed_ice_material)
add_subdirectory(ellipsoidal_iceberg)
add_subdirectory(heat_conduction_profile)
add_subdirectory(rigid_sphere_contact)
add_subdirectory(own_hull)
add_subdirectory(temperature_study)
