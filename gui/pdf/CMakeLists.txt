# bulkshift_pdf: the report as PDF through Qt (QTextDocument on a QPdfWriter, the figures
# drawn from their SVG by QtSvg). Used by bulkshift-gui and, when it is built
# (-DBULKSHIFT_PDF=ON, the default with -DBULKSHIFT_GUI=ON), by `bulkshift assess --format pdf`.
# The public header (report_pdf.hpp) has no Qt type; pdf_html.hpp is for Qt front ends.
find_package(Qt6 6.2 REQUIRED COMPONENTS Gui Svg)
add_library(bulkshift_pdf STATIC src/report_pdf.cpp include/bulkshift/pdf/report_pdf.hpp include/bulkshift/pdf/pdf_html.hpp)
target_include_directories(bulkshift_pdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bulkshift_pdf PUBLIC bulkshift_rules PRIVATE Qt6::Gui Qt6::Svg bulkshift_flags)
