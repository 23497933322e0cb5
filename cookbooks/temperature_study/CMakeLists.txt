# The cookbook's check: the five runs to 60 mm of crushing (about 2 minutes
# on 2 cores) and the paper's findings on them (temperature_study.py --check).
if(ICE_IMPACT_PYTHON)
  set(_python ${ICE_IMPACT_PYTHON})
else()
  set(_python ${Python3_EXECUTABLE})
endif()
add_test(NAME cookbook_temperature_study
         COMMAND ${_python} ${CMAKE_CURRENT_SOURCE_DIR}/temperature_study.py --end-time 0.03
                 --dir ${CMAKE_CURRENT_BINARY_DIR}/cookbook_temperature_study --fresh --check
                 --executable $<TARGET_FILE:ice-impact> "--mpiexec-flags=${_preflags}")
set_tests_properties(cookbook_temperature_study PROPERTIES LABELS cookbook TIMEOUT 900)
