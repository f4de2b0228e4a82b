# libbulkshift_assess: the application layer over core (and rules): case I/O, services.
file(GLOB_RECURSE ASSESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bulkshift_assess STATIC ${ASSESS_SOURCES})
target_include_directories(bulkshift_assess PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bulkshift_assess PUBLIC bulkshift_core bulkshift_rules nlohmann_json::nlohmann_json PRIVATE bulkshift_flags)
bulkshift_pch(bulkshift_assess <nlohmann/json.hpp> <Eigen/Core>)
