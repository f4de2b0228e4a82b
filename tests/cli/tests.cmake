# Tests of the case/material files and of the `bulkshift` executable (included from
# tests/CMakeLists.txt). Label: unit.
#   cli_case_io_test: parseCase / parseMaterial / applySets / loadCase, exact messages.
#   cli_test:         runs the built `bulkshift` as a subprocess: exit codes, exact error
#                     lines, small collide / pour / bench runs, SIGINT cancellation.
add_executable(cli_case_io_test ${CMAKE_CURRENT_LIST_DIR}/case_io_test.cpp)
target_link_libraries(cli_case_io_test PRIVATE bulkshift_assess GTest::gtest_main bulkshift_flags bulkshift_driver_flags)
target_compile_definitions(cli_case_io_test PRIVATE BULKSHIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME cli_case_io_test COMMAND cli_case_io_test)
set_tests_properties(cli_case_io_test PROPERTIES LABELS unit)

add_executable(cli_test ${CMAKE_CURRENT_LIST_DIR}/cli_test.cpp)
target_link_libraries(cli_test PRIVATE GTest::gtest_main bulkshift_flags bulkshift_driver_flags)
bulkshift_test_pch_reuse(cli_test bulkshift_driver_test_pch)
target_compile_definitions(cli_test PRIVATE BULKSHIFT_EXE="$<TARGET_FILE:bulkshift>"
                                            BULKSHIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test bulkshift)
add_test(NAME cli_test COMMAND cli_test)
set_tests_properties(cli_test PROPERTIES LABELS unit)

# Further subprocess tests of the executable, one file per command group (exe_*_test.cpp).
file(GLOB CLI_EXE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/exe_*_test.cpp)
foreach(f ${CLI_EXE_TESTS})
  get_filename_component(n ${f} NAME_WE)
  add_executable(cli_${n} ${f})
  target_link_libraries(cli_${n} PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json bulkshift_flags bulkshift_driver_flags)
  bulkshift_test_pch_reuse(cli_${n} bulkshift_driver_test_pch)
  target_compile_definitions(cli_${n} PRIVATE BULKSHIFT_EXE="$<TARGET_FILE:bulkshift>"
                                              BULKSHIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(cli_${n} bulkshift)
  add_test(NAME cli_${n} COMMAND cli_${n})
  set_tests_properties(cli_${n} PROPERTIES LABELS unit)
endforeach()

# With the Qt PDF renderer (BULKSHIFT_PDF) `bulkshift assess --format pdf` writes report.pdf;
# without it the CLI refuses it. The tests check whichever this build is.
if(BULKSHIFT_PDF)
  foreach(t cli_exe_assess_test cli_exe_report_pdf_test)
    if(TARGET ${t})
      target_compile_definitions(${t} PRIVATE BULKSHIFT_HAVE_PDF=1)
    endif()
  endforeach()
endif()
