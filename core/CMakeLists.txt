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
# Sanitizer build: in the DEM integrator (step, packing, collision, output: no reader reaches
# them, no virtual functions, no casts, every array a std::vector) UBSan's per-access checks
# (alignment, null, pointer-overflow, object-size, vptr) repeat what ASan checks on every load
# and store, and halved the sanitized step's speed; they keep UBSan's arithmetic checks. The
# file-facing sources (checkpoints, specs, model compilation), which the fuzzers reach, keep the
# whole -fsanitize=undefined (docs/robustness.md, "Sanitizers").
if(BULKSHIFT_SANITIZE)
  foreach(src step.cpp packing.cpp collision.cpp output.cpp)
    set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/src/${src} APPEND PROPERTY COMPILE_OPTIONS
                 -fno-sanitize=alignment,null,pointer-overflow,object-size,vptr)
  endforeach()
endif()
