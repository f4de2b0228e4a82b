# ctest labels: unit (fast), validation (physics against analytic results), slow.
# The precompiled headers of the test programs, one per flag family (cmake/Precompiled.cmake):
# the core and validation tests (optimised, with assess and OpenMP), and the test programs that
# only drive (-O0: the rules tests and the subprocess tests of the executable).
bulkshift_test_pch_host(bulkshift_test_pch "bulkshift_assess;GTest::gtest_main;bulkshift_flags"
                        "<gtest/gtest.h>;<nlohmann/json.hpp>;<Eigen/Core>")
bulkshift_test_pch_host(bulkshift_driver_test_pch
                        "GTest::gtest_main;nlohmann_json::nlohmann_json;bulkshift_flags;bulkshift_driver_flags"
                        "<gtest/gtest.h>;<nlohmann/json.hpp>")
function(bulkshift_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bulkshift_assess GTest::gtest_main bulkshift_flags)
  bulkshift_test_pch_reuse(${name} bulkshift_test_pch ${BULKSHIFT_PCH_GCC12_STRING_FALSE_POSITIVES})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label} ENVIRONMENT "BULKSHIFT_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endfunction()

file(GLOB CORE_UNIT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
foreach(f ${CORE_UNIT})
  get_filename_component(n ${f} NAME_WE)
  bulkshift_test(core_${n} unit ${f})
endforeach()
file(GLOB VALIDATION CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*_test.cpp)
foreach(f ${VALIDATION})
  get_filename_component(n ${f} NAME_WE)
  if(n MATCHES "_size_test$|^coal_coarse_calibration_test$|^seed_repose_calibration_test$|^tilt_protocol_test$|^tilt_monotone_test$")
    bulkshift_test(validation_${n} slow ${f})
  else()
    bulkshift_test(validation_${n} validation ${f})
  endif()
endforeach()
# rules/: the rule engine, catalogue and report renderers, linked against rules alone (the
# layer has no assess); label unit unless the file name ends in _validation_test.
file(GLOB RULES_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rules/*_test.cpp)
foreach(f ${RULES_TESTS})
  get_filename_component(n ${f} NAME_WE)
  add_executable(rules_${n} ${f})
  target_link_libraries(rules_${n} PRIVATE bulkshift_rules GTest::gtest_main bulkshift_flags bulkshift_driver_flags)
  bulkshift_test_pch_reuse(rules_${n} bulkshift_driver_test_pch)
  add_test(NAME rules_${n} COMMAND rules_${n})
  set_tests_properties(rules_${n} PROPERTIES LABELS unit ENVIRONMENT "BULKSHIFT_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/tests.cmake)
  include(cli/tests.cmake)
endif()
# `mpirun -np 2 bulkshift sweep` against a local sweep, byte for byte (docs/mpi.md); only in
# an MPI build (-DBULKSHIFT_MPI=ON, on in CI).
if(BULKSHIFT_MPI)
  add_executable(cli_mpi_sweep_test ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_sweep_test.cpp)
  target_link_libraries(cli_mpi_sweep_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json bulkshift_flags bulkshift_driver_flags)
  bulkshift_test_pch_reuse(cli_mpi_sweep_test bulkshift_driver_test_pch)
  target_compile_definitions(cli_mpi_sweep_test PRIVATE BULKSHIFT_EXE="$<TARGET_FILE:bulkshift>"
                             BULKSHIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BULKSHIFT_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(cli_mpi_sweep_test bulkshift)
  add_test(NAME cli_mpi_sweep_test COMMAND cli_mpi_sweep_test)
  set_tests_properties(cli_mpi_sweep_test PROPERTIES LABELS unit TIMEOUT 600)
endif()
add_subdirectory(fuzz)  # libFuzzer targets when BULKSHIFT_FUZZ is ON (tests/fuzz/CMakeLists.txt, scripts/fuzz.sh)

# The tests whose run under the sanitizers takes many minutes (ASan + UBSan, -O2: 5-7 times
# their normal time, docs/robustness.md "Sanitizers"): label sanitizer_long. CI's sanitizer
# stage (scripts/sanitize.sh --ci) runs every unit and validation test but these, to stay
# within CI's time; `scripts/sanitize.sh --validation` runs them all.
foreach(t validation_calibrate_test validation_pile_test validation_roll_coupled_test
          validation_tilt_friction_series_test validation_tilt_rolling_series_test validation_tilt_rate_test)
  if(TEST ${t})
    set_property(TEST ${t} APPEND PROPERTY LABELS sanitizer_long)
  endif()
endforeach()
# Of those, one case each of two runs in CI's sanitizer stage as a test of its own (label
# sanitizer_ci, which only scripts/sanitize.sh --ci selects; the normal stage runs the whole
# binaries): the coupled roll's frozen limit (26 s sanitized in CI) and the viscous-law pile
# (73 s). The other four are one long case each (236-1530 s with the whole UBSan in the DEM
# step). (validation_tilt_test, one case since its protocol comparison became
# tilt_protocol_test, label slow, runs whole: 124 s.)
# COST in the scale of the list below (a sanitized test takes 5-7 times its normal time).
foreach(tc validation_roll_coupled_test:RollCoupled.ImmovableGranularCargoGivesTheFrozenRoll:8
           validation_pile_test:Pile.ViscousLawHeapCreeps:24)
  string(REPLACE ":" ";" p ${tc})
  list(GET p 0 t)
  list(GET p 1 c)
  list(GET p 2 cost)
  if(TEST ${t})
    add_test(NAME ${t}.${c} COMMAND ${t} --gtest_filter=${c})
    # A filter that selects nothing passes in GoogleTest ("0 tests"): that fails here.
    set_tests_properties(${t}.${c} PROPERTIES LABELS sanitizer_ci COST ${cost}
                         ENVIRONMENT "BULKSHIFT_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
                         FAIL_REGULAR_EXPRESSION "\\[  PASSED  \\] 0 tests")
  endif()
endforeach()
# ctest -j starts the most costly tests first (COST); on a fresh clone, with no timings of an
# earlier run, it would otherwise start them in number order and the longest could start last.
# Seconds of a normal run on 2 cores (the order is what matters).
foreach(tc cli_exe_resume_test:60 validation_tilt_test:50 validation_tilt_friction_series_test:120
           validation_calibrate_test:170 validation_tilt_rolling_series_test:120 validation_pile_test:40
           validation_roll_coupled_test:30 cli_exe_sweep_test:15 core_observer_test:15 cli_test:15
           core_tilt_services_test:15)
  string(REPLACE ":" ";" p ${tc})
  list(GET p 0 t)
  list(GET p 1 c)
  if(TEST ${t})
    set_property(TEST ${t} PROPERTY COST ${c})
  endif()
endforeach()
