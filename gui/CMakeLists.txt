# bulkshift-gui: the Qt6 Widgets desktop application, a thin front end over assess
# (docs/gui.md). Built only with -DBULKSHIFT_GUI=ON.
find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Svg Concurrent Test)
set(CMAKE_AUTOMOC ON)

# Everything but main(): the window, pages, views and adapters (tests link this too).
file(GLOB GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp)
add_library(bulkshift_gui STATIC ${GUI_SOURCES})
target_include_directories(bulkshift_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bulkshift_gui PUBLIC bulkshift_assess bulkshift_pdf Qt6::Widgets Qt6::Svg Qt6::Concurrent PRIVATE bulkshift_flags)
target_compile_definitions(bulkshift_gui PRIVATE BULKSHIFT_VERSION="${PROJECT_VERSION}"
                                                 BULKSHIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bulkshift_pch(bulkshift_gui <nlohmann/json.hpp> <Eigen/Core> <QtWidgets> <QtSvg> <QtConcurrent>)

add_executable(bulkshift-gui ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(bulkshift-gui PRIVATE bulkshift_gui bulkshift_flags)
target_compile_definitions(bulkshift-gui PRIVATE BULKSHIFT_VERSION="${PROJECT_VERSION}" BULKSHIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# QTest tests (tests/gui/*_test.cpp), one executable each; label unit; offscreen platform.
if(BULKSHIFT_TESTS)
  enable_testing()  # the top level enables it after add_subdirectory(gui)
  file(GLOB GUI_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/gui/*_test.cpp)
  foreach(f ${GUI_TESTS})
    get_filename_component(n ${f} NAME_WE)
    add_executable(gui_${n} ${f})
    target_link_libraries(gui_${n} PRIVATE bulkshift_gui Qt6::Test bulkshift_flags bulkshift_driver_flags)
    target_compile_definitions(gui_${n} PRIVATE BULKSHIFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME gui_${n} COMMAND gui_${n})
    set_tests_properties(gui_${n} PROPERTIES LABELS unit TIMEOUT 300
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen;BULKSHIFT_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_WAIT_POLICY=passive")
  endforeach()
endif()
