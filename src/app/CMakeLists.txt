# The Qt desktop application: the widgets, document and workers in fetalprint_app_lib (so tests link them),
# and a thin executable. Layout in ui/, slice and preview shaders in shaders/, embedded as Qt resources.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Concurrent)

add_library(fetalprint_app_lib STATIC
  app_settings.cpp
  background_task.cpp
  export_controller.cpp
  export_naming.cpp
  gl_support.cpp
  histogram_widget.cpp
  main_window.cpp
  mesh_view.cpp
  placeholder_label.cpp
  print_mask_preview.cpp
  print_prep_panel.cpp
  print_size.cpp
  region_editor.cpp
  scan_document.cpp
  screenshot_tour.cpp
  slice_geometry.cpp
  slice_region_tool.cpp
  slice_view.cpp
  stage_progress_widget.cpp
  surface_extractor_factory.cpp
  user_dialogs.cpp
  volume_textures.cpp
  ${PROJECT_SOURCE_DIR}/ui/main_window.ui
)
set_target_properties(fetalprint_app_lib PROPERTIES
  AUTOMOC ON
  AUTOUIC ON
  AUTOUIC_SEARCH_PATHS ${PROJECT_SOURCE_DIR}/ui)
target_include_directories(fetalprint_app_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fetalprint_app_lib
  PUBLIC fetalprint_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent
  PRIVATE fetalprint_warnings)
if(TARGET fetalprint_gl)
  target_link_libraries(fetalprint_app_lib PRIVATE fetalprint_gl)
  target_compile_definitions(fetalprint_app_lib PRIVATE FETALPRINT_HAVE_GL_EXTRACTOR=1)
endif()

qt_add_resources(fetalprint_app_lib fetalprint_app_shaders
  PREFIX /shaders
  BASE ${PROJECT_SOURCE_DIR}/shaders
  FILES
    ${PROJECT_SOURCE_DIR}/shaders/slice.vert
    ${PROJECT_SOURCE_DIR}/shaders/slice.frag
    ${PROJECT_SOURCE_DIR}/shaders/mesh.vert
    ${PROJECT_SOURCE_DIR}/shaders/mesh.frag)

add_executable(fetalprint main.cpp)
target_link_libraries(fetalprint PRIVATE fetalprint_app_lib fetalprint_warnings)
target_compile_definitions(fetalprint PRIVATE FETALPRINT_VERSION="${PROJECT_VERSION}")
