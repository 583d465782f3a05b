# One test executable per layer; tests mirror sources one to one (tests/core/<file>_test.cpp).
set(FETALPRINT_TEST_DEFS
  FETALPRINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FETALPRINT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

add_library(fetalprint_test_support STATIC support/test_support.cpp support/mask_shapes.cpp support/compression.cpp support/kretz_writer.cpp
  support/zip_writer.cpp support/dicom_writer.cpp support/blobby_mask.cpp support/mesh_distance.cpp
  support/mesh_shapes.cpp)
target_link_libraries(fetalprint_test_support PUBLIC fetalprint_core PRIVATE GTest::gtest ZLIB::ZLIB PkgConfig::MINIZIP gdcmMSFF)
target_include_directories(fetalprint_test_support SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
target_include_directories(fetalprint_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fetalprint_test_support PRIVATE ${FETALPRINT_TEST_DEFS})

add_executable(fetalprint_core_tests
  core/error_test.cpp
  core/conversion_memory_test.cpp
  core/huge_page_allocator_test.cpp
  core/parallel_for_test.cpp
  core/segmentation/threshold_test.cpp
  core/segmentation/connected_components_test.cpp
  core/segmentation/mask_runs_test.cpp
  core/segmentation/speckle_filter_test.cpp
  core/segmentation/crop_mask_test.cpp
  core/mesh/tetrahedra_table_test.cpp
  core/mesh/marching_tetrahedra_test.cpp
  core/mesh/mesh_check_test.cpp
  core/mesh/smoothing_test.cpp
  core/mesh/vertex_rings_test.cpp
  core/mesh/decimation_test.cpp
  core/mesh/polygon_triangulation_test.cpp
  core/mesh/plane_cut_test.cpp
  core/mesh/print_frame_test.cpp
  core/mesh/thin_parts_test.cpp
  core/mesh/print_summary_test.cpp
  core/mesh/print_preparation_test.cpp
  core/io/stl_test.cpp
  core/io/threemf_writer_test.cpp
  core/pipeline_test.cpp
  core/stage_test.cpp
  core/io/atomic_file_test.cpp
  core/io/metaimage_writer_test.cpp
  core/io/kretz_reader_test.cpp
  core/io/header_text_test.cpp
  core/io/data_file_test.cpp
  core/io/inflate_test.cpp
  core/io/sample_conversion_test.cpp
  core/io/metaimage_reader_test.cpp
  core/io/nrrd_reader_test.cpp
  core/io/nifti_reader_test.cpp
  core/io/raw_reader_test.cpp
  core/io/volume_reader_test.cpp
  core/io/zip_archive_reader_test.cpp
  core/io/dicom_reader_test.cpp
  core/io/dicom_structure_test.cpp
  core/io/slice_stack_test.cpp
  core/degenerate_inputs_test.cpp
)
target_link_libraries(fetalprint_core_tests PRIVATE fetalprint_core fetalprint_phantom fetalprint_test_support GTest::gtest_main ZLIB::ZLIB fetalprint_warnings)
target_compile_definitions(fetalprint_core_tests PRIVATE ${FETALPRINT_TEST_DEFS})
# The GDCM half of the DICOM reader is tested through files, and its sequence parsing also directly: in the
# default build that code lives in the module, so the test compiles its source.
target_sources(fetalprint_core_tests PRIVATE core/io/dicom_sequence_test.cpp
  $<$<BOOL:${FETALPRINT_DICOM_MODULE}>:${PROJECT_SOURCE_DIR}/src/core/io/dicom_sequence.cpp>)
target_link_libraries(fetalprint_core_tests PRIVATE gdcmMSFF)
target_include_directories(fetalprint_core_tests SYSTEM PRIVATE ${GDCM_INCLUDE_DIRS})
gtest_discover_tests(fetalprint_core_tests PROPERTIES LABELS core TIMEOUT 300 DISCOVERY_TIMEOUT 60)

add_executable(fetalprint_cli_tests cli/cli_options_test.cpp)
target_link_libraries(fetalprint_cli_tests PRIVATE fetalprint_cli_options GTest::gtest_main fetalprint_warnings)
gtest_discover_tests(fetalprint_cli_tests PROPERTIES LABELS core TIMEOUT 60 DISCOVERY_TIMEOUT 60)

add_executable(fetalprint_e2e_tests e2e/cli_e2e_test.cpp e2e/cli_print_e2e_test.cpp e2e/phantom_e2e_test.cpp
  e2e/cancellation_test.cpp e2e/dicom_e2e_test.cpp)
target_link_libraries(fetalprint_e2e_tests PRIVATE fetalprint_core fetalprint_phantom fetalprint_test_support GTest::gtest_main fetalprint_warnings)
target_compile_definitions(fetalprint_e2e_tests PRIVATE ${FETALPRINT_TEST_DEFS}
  FETALPRINT_CLI_PATH="$<TARGET_FILE:fetalprint-cli>" FETALPRINT_PHANTOM_TOOL_PATH="$<TARGET_FILE:fetalprint-phantom>")
if(FETALPRINT_SANITIZE)
  target_compile_definitions(fetalprint_e2e_tests PRIVATE FETALPRINT_SANITIZED_BUILD)  # smaller phantoms
endif()
if(FETALPRINT_BUILD_GL AND TARGET fetalprint_gpu_backend)
  target_compile_definitions(fetalprint_e2e_tests PRIVATE FETALPRINT_CLI_HAS_GL)  # the CLI has --backend gpu
endif()
add_dependencies(fetalprint_e2e_tests fetalprint-cli fetalprint-phantom)
gtest_discover_tests(fetalprint_e2e_tests PROPERTIES LABELS e2e TIMEOUT 600 DISCOVERY_TIMEOUT 60)

add_executable(fetalprint_phantom_tests
  phantom/fetal_phantom_test.cpp
  phantom/phantom_grid_test.cpp
  tools/phantom_main_test.cpp
)
target_link_libraries(fetalprint_phantom_tests PRIVATE fetalprint_phantom fetalprint_core fetalprint_test_support GTest::gtest_main fetalprint_warnings)
target_compile_definitions(fetalprint_phantom_tests PRIVATE ${FETALPRINT_TEST_DEFS}
  FETALPRINT_PHANTOM_TOOL_PATH="$<TARGET_FILE:fetalprint-phantom>")
add_dependencies(fetalprint_phantom_tests fetalprint-phantom)
gtest_discover_tests(fetalprint_phantom_tests PROPERTIES LABELS core TIMEOUT 300 DISCOVERY_TIMEOUT 60)

if(TARGET fetalprint_gl)
  # GL tests run headless through OSMesa (llvmpipe); they fail, not skip, when no GL 4.3 context can be made.
  set(FETALPRINT_GL_TEST_SOURCES
    gl/gl_test_context.cpp
    gl/mesh_compare.cpp
    gl/gl_functions_test.cpp
    gl/gl_buffer_test.cpp
    gl/shader_program_test.cpp
    gl/shader_sources_test.cpp
    gl/osmesa_context_test.cpp
    gl/gpu_marching_tetrahedra_test.cpp
    gl/gpu_backend_test.cpp
    gl/extractor_policy_test.cpp
  )
  if(TARGET fetalprint_egl)
    list(APPEND FETALPRINT_GL_TEST_SOURCES gl/egl_context_test.cpp)
  endif()
  add_executable(fetalprint_gl_tests ${FETALPRINT_GL_TEST_SOURCES})
  target_link_libraries(fetalprint_gl_tests PRIVATE fetalprint_gl fetalprint_osmesa fetalprint_gpu_backend
    $<TARGET_NAME_IF_EXISTS:fetalprint_egl> fetalprint_test_support GTest::gtest_main fetalprint_warnings)
  target_compile_definitions(fetalprint_gl_tests PRIVATE ${FETALPRINT_TEST_DEFS})
  if(TARGET fetalprint_phantom)
    target_link_libraries(fetalprint_gl_tests PRIVATE fetalprint_phantom)
    target_compile_definitions(fetalprint_gl_tests PRIVATE FETALPRINT_HAVE_PHANTOM)
  endif()
  gtest_discover_tests(fetalprint_gl_tests PROPERTIES LABELS gl TIMEOUT 600 DISCOVERY_TIMEOUT 60)
endif()

if(TARGET fetalprint_app_lib)
  # Qt tests of the desktop application, under Xvfb (Qt gets an OpenGL 4.3 core context from llvmpipe there).
  # One ctest per QTest class; the executable runs every class when given none.
  find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
  set(FETALPRINT_APP_TEST_CLASSES
    AutomaticPrintCheckTest BackgroundTaskTest BaseCutPanelTest BaseCutTest ExportControllerTest ExportNamingTest HelpDialogsTest
    HistogramWidgetTest MainWindowKeyboardTest MainWindowLayoutTest MainWindowOpenTest MainWindowStateTest MeshViewTest
    PrintCheckPanelTest PrintPrepPanelTest PrintSizeTest RegionEditorTest ScanPanelTest SliceGeometryTest
    SliceRegionToolTest SliceViewTest TranslationsTest UserMessagesTest VoxelSourceTest)
  add_executable(fetalprint_app_tests
    app/app_test_main.cpp
    app/app_test_support.cpp
    app/automatic_print_check_test.cpp
    app/background_task_test.cpp
    app/base_cut_panel_test.cpp
    app/base_cut_test.cpp
    app/export_controller_test.cpp
    app/export_naming_test.cpp
    app/help_dialogs_test.cpp
    app/histogram_widget_test.cpp
    app/main_window_keyboard_test.cpp
    app/main_window_layout_test.cpp
    app/main_window_open_test.cpp
    app/main_window_state_test.cpp
    app/mesh_view_test.cpp
    app/print_check_panel_test.cpp
    app/print_prep_panel_test.cpp
    app/print_size_test.cpp
    app/region_editor_test.cpp
    app/scan_panel_test.cpp
    app/slice_geometry_test.cpp
    app/slice_region_tool_test.cpp
    app/slice_view_test.cpp
    app/translations_test.cpp
    app/user_messages_test.cpp
    app/voxel_source_test.cpp
  )
  set_target_properties(fetalprint_app_tests PROPERTIES AUTOMOC ON)
  target_link_libraries(fetalprint_app_tests PRIVATE fetalprint_app_lib fetalprint_phantom fetalprint_test_support Qt6::Test
    fetalprint_warnings)
  target_compile_definitions(fetalprint_app_tests PRIVATE ${FETALPRINT_TEST_DEFS}
    FETALPRINT_VERSION_FOR_TESTS="${PROJECT_VERSION}")
  foreach(test_class IN LISTS FETALPRINT_APP_TEST_CLASSES)
    set(screen 1600x1000x24)
    if(test_class STREQUAL MainWindowLayoutTest)
      set(screen 2000x1200x24)  # room for the 1920×1080 window
    endif()
    add_test(NAME app.${test_class}
      COMMAND xvfb-run -a -s "-screen 0 ${screen}" $<TARGET_FILE:fetalprint_app_tests> ${test_class})
    set_tests_properties(app.${test_class} PROPERTIES LABELS app TIMEOUT 600)
  endforeach()
  # cmake --install into a temporary root and the CPack .deb, each started as `fetalprint --version`.
  include(GNUInstallDirs)
  set(install_dicom_module "")
  if(FETALPRINT_DICOM_MODULE)
    set(install_dicom_module ${CMAKE_INSTALL_LIBDIR}/fetalprint/libfetalprint_dicom.so)
  endif()
  add_test(NAME e2e.Install
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-test
            -DVERSION=${PROJECT_VERSION} -DDICOM_MODULE=${install_dicom_module} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e/install_test.cmake)
  set_tests_properties(e2e.Install PROPERTIES LABELS e2e TIMEOUT 600)
  # Exercise the compute-shader extractor in the app even though Xvfb's renderer is llvmpipe.
  set_tests_properties(app.ExportControllerTest PROPERTIES ENVIRONMENT FETALPRINT_EXTRACTOR=gpu)
endif()
