# The core library: Qt-free, GL-free. Sources listed explicitly.
add_library(fetalprint_core STATIC
  error.cpp
  huge_page_allocator.cpp
  io/metaimage_writer.cpp
  volume.cpp
  segmentation/threshold.cpp
  segmentation/connected_components.cpp
  segmentation/mask_runs.cpp
  segmentation/speckle_filter.cpp
  segmentation/crop_mask.cpp
  mesh/marching_tetrahedra.cpp
  mesh/mesh_check.cpp
  mesh/smoothing.cpp
  mesh/vertex_rings.cpp
  mesh/decimation.cpp
  mesh/quadric_collapse.cpp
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
  PRIVATE ZLIB::ZLIB meshoptimizer::meshoptimizer PkgConfig::MINIZIP fetalprint_warnings)

# DICOM through GDCM (io/dicom_toolkit.cpp, io/dicom_sequence.cpp). By default a module the core opens on the first
# DICOM file, so that no other process loads GDCM (~25 ms and ~13 MB at every start); linked into the core when the
# option is off.
include(GNUInstallDirs)
if(FETALPRINT_DICOM_MODULE)
  add_library(fetalprint_dicom MODULE io/dicom_toolkit.cpp io/dicom_sequence.cpp io/dicom_structure.cpp
                                      io/header_text.cpp io/sample_conversion.cpp io/data_file.cpp io/inflate.cpp
                                      error.cpp huge_page_allocator.cpp)
  target_include_directories(fetalprint_dicom PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_include_directories(fetalprint_dicom SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
  target_compile_definitions(fetalprint_dicom PRIVATE FETALPRINT_DICOM_MODULE_BUILD)
  target_link_libraries(fetalprint_dicom PRIVATE gdcmMSFF ZLIB::ZLIB fetalprint_warnings)
  target_link_options(fetalprint_dicom PRIVATE -Wl,--no-undefined)
  set_target_properties(fetalprint_dicom PROPERTIES PREFIX lib OUTPUT_NAME fetalprint_dicom
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  file(RELATIVE_PATH module_from_bin /usr/${CMAKE_INSTALL_BINDIR} /usr/${CMAKE_INSTALL_LIBDIR}/fetalprint)
  set_source_files_properties(io/dicom_file.cpp PROPERTIES COMPILE_DEFINITIONS
    "FETALPRINT_DICOM_MODULE;FETALPRINT_DICOM_MODULE_FROM_BIN=\"${module_from_bin}\";FETALPRINT_DICOM_MODULE_BUILD_PATH=\"$<TARGET_FILE:fetalprint_dicom>\"")
  target_link_libraries(fetalprint_core PRIVATE ${CMAKE_DL_LIBS})
  add_dependencies(fetalprint_core fetalprint_dicom)  # every program of the build finds it built
  install(TARGETS fetalprint_dicom LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/fetalprint)
else()
  target_sources(fetalprint_core PRIVATE io/dicom_toolkit.cpp io/dicom_sequence.cpp)
  target_link_libraries(fetalprint_core PRIVATE gdcmMSFF)
  # GDCM's headers are not ours to keep warning-free.
  target_include_directories(fetalprint_core SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
endif()
