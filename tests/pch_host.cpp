// Empty: the one source of the object libraries that build the test programs' precompiled
// headers (cmake/Precompiled.cmake, bulkshift_test_pch_host).
