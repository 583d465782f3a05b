# The core library: Qt-free, GL-free. Sources listed explicitly.
add_library(fetalprint_core STATIC
  error.cpp
  io/metaimage_writer.cpp
  volume.cpp
  segmentation/threshold.cpp
  segmentation/connected_components.cpp
  segmentation/mask_runs.cpp
  segmentation/speckle_filter.cpp
  mesh/marching_tetrahedra.cpp
  mesh/mesh_check.cpp
  mesh/smoothing.cpp
  mesh/vertex_rings.cpp
  mesh/decimation.cpp
  mesh/polygon_triangulation.cpp
  mesh/plane_cut.cpp
  mesh/print_frame.cpp
  mesh/thin_parts.cpp
  mesh/print_summary.cpp
  mesh/print_preparation.cpp
  io/atomic_file.cpp
  io/stl.cpp
  io/threemf_writer.cpp
  pipeline.cpp
  stage.cpp
  conversion_memory.cpp
  io/kretz_reader.cpp
  io/header_text.cpp
  io/data_file.cpp
  io/inflate.cpp
  io/sample_conversion.cpp
  io/metaimage_reader.cpp
  io/nrrd_reader.cpp
  io/nifti_reader.cpp
  io/raw_reader.cpp
  io/volume_reader.cpp
  io/zip_archive_reader.cpp
  io/dicom_structure.cpp
  io/dicom_file.cpp
  io/slice_stack.cpp
  io/dicom_reader.cpp
)
target_include_directories(fetalprint_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fetalprint_core PUBLIC Threads::Threads
  PRIVATE ZLIB::ZLIB meshoptimizer::meshoptimizer PkgConfig::MINIZIP gdcmMSFF fetalprint_warnings)
# GDCM's headers are not ours to keep warning-free.
target_include_directories(fetalprint_core SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
