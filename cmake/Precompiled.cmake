# Precompiled headers (BULKSHIFT_PCH, on by default; README "Building by hand", docs/robustness.md "In CI").
#
# Two out of three translation units include nlohmann/json.hpp (through the assess headers,
# whose request and result types hold documents), and parsing it with GoogleTest and Eigen
# takes about 4 s of each unit's compile time here. A library precompiles them once for all
# its sources (bulkshift_pch). Every test program is one source, so a header of its own would
# cost as much as it saves: the test programs of one flag family reuse the header of a host
# target with the same flags (bulkshift_test_pch_reuse). Clang refuses a header built with
# another optimisation level, OpenMP setting or macro value, so a family is defined by those.
#
# The headers are only third-party and standard ones; a source that forgets an include of
# its own still fails to compile, but one that forgets <nlohmann/json.hpp> or <string> would
# not. Configure with -DBULKSHIFT_PCH=OFF to check that.
option(BULKSHIFT_PCH "Precompile the heavy third-party headers (nlohmann-json, GoogleTest, Eigen, Qt)" ON)

set(BULKSHIFT_PCH_STD <algorithm> <cmath> <cstdio> <filesystem> <functional> <map> <memory> <optional>
    <sstream> <string> <vector>)

# One precompiled header for the sources of a library or executable: the standard headers
# above and the given third-party ones.
function(bulkshift_pch target)
  if(BULKSHIFT_PCH)
    target_precompile_headers(${target} PRIVATE ${BULKSHIFT_PCH_STD} ${ARGN})
  endif()
endfunction()

# A host target for a family of single-source test programs: an object library linked like
# them (`links`, the same libraries and flag targets, hence the same definitions and options),
# which builds the header (`headers`, with the standard ones) that they reuse. Its one source,
# tests/pch_host.cpp, is empty. CMake adds -Winvalid-pch: with -Werror (CI) a member whose
# flags drift from its host's fails the build instead of silently parsing the headers again.
function(bulkshift_test_pch_host host links headers)
  if(BULKSHIFT_PCH)
    add_library(${host} OBJECT ${PROJECT_SOURCE_DIR}/tests/pch_host.cpp)
    target_link_libraries(${host} PRIVATE ${links})
    target_precompile_headers(${host} PRIVATE ${BULKSHIFT_PCH_STD} ${headers})
  endif()
endfunction()

# GCC 12's middle-end warnings have known false positives inside libstdc++'s std::string when
# it is inlined into the caller (-Warray-bounds, -Wstringop-overread, -Wstringop-overflow,
# -Wrestrict: GCC bugs 105651, 105329 and their duplicates). With the precompiled header the
# inlining of the optimised tilt tests changes (they push string literals into a vector of
# --set edits) and GCC reports them there, in /usr/include/c++/12/bits/char_traits.h. The
# optimised test family passes these to bulkshift_test_pch_reuse; the libraries, the
# executables and the unoptimised tests keep every warning.
set(BULKSHIFT_PCH_GCC12_STRING_FALSE_POSITIVES)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(BULKSHIFT_PCH_GCC12_STRING_FALSE_POSITIVES -Wno-array-bounds -Wno-stringop-overread -Wno-stringop-overflow
      -Wno-restrict)
endif()

# A member of a family reuses its host's header; further arguments are compile options the
# members of that family need because of it (above).
function(bulkshift_test_pch_reuse target host)
  if(BULKSHIFT_PCH)
    target_precompile_headers(${target} REUSE_FROM ${host})
    if(ARGN)
      target_compile_options(${target} PRIVATE ${ARGN})
    endif()
  endif()
endfunction()
