# bulkshift: the command-line front end (Boost.Program_options), thin over assess.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bulkshift ${CLI_SOURCES})
target_link_libraries(bulkshift PRIVATE bulkshift_assess Boost::program_options bulkshift_flags)
