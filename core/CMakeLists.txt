# libbulkshift_core: the 2D DEM engine. Depends on Eigen (and OpenMP) only: no Qt, no
# Boost, no JSON (checked by tests/core/dependency_test).
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bulkshift_core STATIC ${CORE_SOURCES})
target_include_directories(bulkshift_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bulkshift_core PUBLIC Eigen3::Eigen PRIVATE bulkshift_flags)
if(BULKSHIFT_OPENMP)
  target_link_libraries(bulkshift_core PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(bulkshift_core PUBLIC BULKSHIFT_HAVE_OPENMP=1)
endif()
target_compile_definitions(bulkshift_core PUBLIC BULKSHIFT_VERSION="${PROJECT_VERSION}")
