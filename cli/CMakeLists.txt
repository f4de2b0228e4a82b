# bulkshift: the command-line front end (Boost.Program_options), thin over assess.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bulkshift ${CLI_SOURCES})
target_link_libraries(bulkshift PRIVATE bulkshift_assess Boost::program_options bulkshift_flags)
bulkshift_pch(bulkshift <nlohmann/json.hpp> <Eigen/Core> <boost/program_options.hpp>)
if(BULKSHIFT_PDF)
  # `bulkshift assess --format pdf` (gui/pdf); without it the CLI says PDF is not in this build.
  target_link_libraries(bulkshift PRIVATE bulkshift_pdf)
  target_compile_definitions(bulkshift PRIVATE BULKSHIFT_HAVE_PDF=1)
endif()
if(BULKSHIFT_MPI)
  # `mpirun -np N bulkshift sweep`: only cli/sweep_mpi.cpp includes <mpi.h> (a system include
  # through the imported target); assess, core and rules know nothing of MPI.
  target_link_libraries(bulkshift PRIVATE MPI::MPI_CXX)
  target_compile_definitions(bulkshift PRIVATE BULKSHIFT_HAVE_MPI=1)
endif()
