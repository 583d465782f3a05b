# The synthetic fetal ultrasound phantom (known answer): used by tests, benchmarks, fetalprint-phantom and the
# bundled sample. Depends on core only for Volume and Progress.
add_library(fetalprint_phantom STATIC
  fetal_phantom.cpp
  phantom_grid.cpp
)
target_include_directories(fetalprint_phantom PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fetalprint_phantom PUBLIC fetalprint_core PRIVATE fetalprint_warnings)
