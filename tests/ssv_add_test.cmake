# ssv_add_test(<source.cpp> LIBS <targets...>)
# One GoogleTest executable per test source: tests/geometry/foo_test.cpp -> foo_test.
# Tests run from the source root so that relative paths such as data/ and tests/data/ resolve.
function(ssv_add_test source)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE SSV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             SSV_BINARY_DIR="${PROJECT_BINARY_DIR}"
                                             $<$<BOOL:${SSV_SANITIZE}>:SSV_SANITIZED=1>)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
  # The executables of each label (ssv_tests_<label> in tests/CMakeLists.txt builds them).
  foreach(_label ${ARG_LABELS})
    set_property(GLOBAL APPEND PROPERTY SSV_TESTS_${_label} ${name})
  endforeach()
endfunction()
