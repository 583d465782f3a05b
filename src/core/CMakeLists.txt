# The core library: Qt-free, GL-free. Sources listed explicitly.
add_library(fetalprint_core STATIC
  error.cpp
  metaimage_writer.cpp
  volume.cpp
  threshold.cpp
  connected_components.cpp
  marching_tetrahedra.cpp
  mesh_check.cpp
  smoothing.cpp
  atomic_file.cpp
  stl.cpp
  pipeline.cpp
  kretz_reader.cpp
  header_text.cpp
  data_file.cpp
  inflate.cpp
  sample_conversion.cpp
  metaimage_reader.cpp
  nrrd_reader.cpp
  nifti_reader.cpp
  raw_reader.cpp
  volume_reader.cpp
)
target_include_directories(fetalprint_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fetalprint_core PUBLIC Threads::Threads PRIVATE ZLIB::ZLIB fetalprint_warnings)
