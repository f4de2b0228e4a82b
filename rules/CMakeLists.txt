# libbulkshift_rules: rule engine, rule catalogue, report model and renderers, and the SVG
# plot writer they share with assess (nlohmann-json only; no Qt, no Boost, nothing of assess).
file(GLOB_RECURSE RULES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(bulkshift_rules STATIC ${RULES_SOURCES})
target_include_directories(bulkshift_rules PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bulkshift_rules PUBLIC nlohmann_json::nlohmann_json PRIVATE bulkshift_flags)
# The catalogue's place in the source tree, the last fallback of Catalogue::defaultRoot()
# (after $BULKSHIFT_CATALOGUE and $BULKSHIFT_SOURCE_DIR/rules/catalogue).
target_compile_definitions(bulkshift_rules PRIVATE BULKSHIFT_RULES_CATALOGUE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/catalogue")
bulkshift_pch(bulkshift_rules <nlohmann/json.hpp>)
