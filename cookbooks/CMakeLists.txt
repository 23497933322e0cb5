# Cookbooks that bring their own code (plugins) and checks: built with the
# program, their tests labelled 'cookbook' (ctest -L cookbook).
add_subdirectory(first_run)
add_subdirectory(crushed_ice_material)
add_subdirectory(ellipsoidal_iceberg)
add_subdirectory(temperature_study)
