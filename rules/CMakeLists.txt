# libbulkshift_rules: rule engine, rule catalogue and report renderers (nlohmann-json only).
# The rule sets arrive with the assessment issue; the library is a placeholder until then.
file(GLOB RULES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(RULES_SOURCES)
  add_library(bulkshift_rules STATIC ${RULES_SOURCES})
  target_include_directories(bulkshift_rules PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(bulkshift_rules PUBLIC nlohmann_json::nlohmann_json PRIVATE bulkshift_flags)
else()
  add_library(bulkshift_rules INTERFACE)
endif()
