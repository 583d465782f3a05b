# Google Benchmark targets, one per layer; scripts/bench.sh runs every fetalprint_bench_* binary.
if(TARGET fetalprint_phantom)
  add_executable(fetalprint_bench_pipeline pipeline_bench.cpp)
  target_link_libraries(fetalprint_bench_pipeline PRIVATE fetalprint_core fetalprint_phantom benchmark::benchmark fetalprint_warnings)
  # The distance measure is the tests' own, compiled in so the benchmarks build without the tests.
  add_executable(fetalprint_bench_decimation decimation_bench.cpp ${PROJECT_SOURCE_DIR}/tests/support/mesh_distance.cpp)
  target_include_directories(fetalprint_bench_decimation PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(fetalprint_bench_decimation PRIVATE fetalprint_core fetalprint_phantom benchmark::benchmark fetalprint_warnings)
endif()
if(TARGET fetalprint_test_support)
  add_executable(fetalprint_bench_kretz kretz_reader_bench.cpp)
  target_link_libraries(fetalprint_bench_kretz PRIVATE fetalprint_core fetalprint_test_support benchmark::benchmark fetalprint_warnings)
endif()
if(TARGET fetalprint_gl)
  # CPU reference vs compute shader; scripts/gpu_bench.sh runs it with --gl-context=egl on a GPU machine.
  add_executable(fetalprint_bench_gl gl_marching_tetrahedra_bench.cpp)
  target_link_libraries(fetalprint_bench_gl PRIVATE fetalprint_gl $<TARGET_NAME_IF_EXISTS:fetalprint_osmesa>
    $<TARGET_NAME_IF_EXISTS:fetalprint_egl> benchmark::benchmark fetalprint_warnings)
  target_compile_definitions(fetalprint_bench_gl PRIVATE $<$<TARGET_EXISTS:fetalprint_osmesa>:FETALPRINT_HAVE_OSMESA>
    $<$<TARGET_EXISTS:fetalprint_egl>:FETALPRINT_HAVE_EGL>)
  if(TARGET fetalprint_phantom)
    target_link_libraries(fetalprint_bench_gl PRIVATE fetalprint_phantom)
    target_compile_definitions(fetalprint_bench_gl PRIVATE FETALPRINT_HAVE_PHANTOM)
  else()
    target_sources(fetalprint_bench_gl PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/blobby_mask.cpp)
    target_include_directories(fetalprint_bench_gl PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  endif()
endif()
