# One test executable per layer; tests mirror sources one to one (tests/core/<file>_test.cpp).
set(FETALPRINT_TEST_DEFS
  FETALPRINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FETALPRINT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

add_library(fetalprint_test_support STATIC support/test_support.cpp support/mask_shapes.cpp)
target_link_libraries(fetalprint_test_support PUBLIC fetalprint_core)
target_include_directories(fetalprint_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fetalprint_test_support PRIVATE ${FETALPRINT_TEST_DEFS})

add_executable(fetalprint_core_tests
  core/error_test.cpp
  core/threshold_test.cpp
  core/connected_components_test.cpp
  core/tetrahedra_table_test.cpp
  core/marching_tetrahedra_test.cpp
  core/mesh_check_test.cpp
  core/smoothing_test.cpp
  core/stl_test.cpp
  core/pipeline_test.cpp
  core/metaimage_writer_test.cpp
)
target_link_libraries(fetalprint_core_tests PRIVATE fetalprint_core fetalprint_test_support GTest::gtest_main ZLIB::ZLIB fetalprint_warnings)
target_compile_definitions(fetalprint_core_tests PRIVATE ${FETALPRINT_TEST_DEFS})
gtest_discover_tests(fetalprint_core_tests PROPERTIES LABELS core TIMEOUT 300 DISCOVERY_TIMEOUT 60)
