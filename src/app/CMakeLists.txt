# The Qt desktop application: the widgets, document and workers in fetalprint_app_lib (so tests link them),
# and a thin executable. Layout in ui/, slice and preview shaders in shaders/, embedded as Qt resources.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Concurrent)
# lrelease from Debian's qt6-l10n-tools (Qt's CMake wrapper qt_add_lrelease would need all of qt6-tools-dev).
find_program(FETALPRINT_LRELEASE NAMES lrelease lrelease-qt6 HINTS ${QT6_INSTALL_PREFIX}/${QT6_INSTALL_LIBEXECS}
             /usr/lib/qt6/bin REQUIRED)

add_library(fetalprint_app_lib STATIC
  app_settings.cpp
  background_task.cpp
  base_cut.cpp
  base_cut_overlay.cpp
  base_cut_panel.cpp
  elided_label.cpp
  export_controller.cpp
  export_format_combo.cpp
  export_naming.cpp
  gl_support.cpp
  help_dialogs.cpp
  histogram_widget.cpp
  main_window.cpp
  wheel_guard.cpp
  mesh_view.cpp
  placeholder_label.cpp
  automatic_print_check.cpp
  print_check.cpp
  print_check_panel.cpp
  print_mask_preview.cpp
  print_prep_panel.cpp
  print_report_text.cpp
  print_size.cpp
  region_editor.cpp
  scan_document.cpp
  scan_memory.cpp
  scan_panel.cpp
  screenshot_tour.cpp
  slice_geometry.cpp
  slice_region_tool.cpp
  slice_view.cpp
  stage_progress_widget.cpp
  surface_extractor_factory.cpp
  translations.cpp
  user_dialogs.cpp
  user_messages.cpp
  volume_textures.cpp
  voxel_source.cpp
  ${PROJECT_SOURCE_DIR}/ui/main_window.ui
)
set_target_properties(fetalprint_app_lib PROPERTIES
  AUTOMOC ON
  AUTOUIC ON
  AUTOUIC_SEARCH_PATHS ${PROJECT_SOURCE_DIR}/ui)
target_include_directories(fetalprint_app_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fetalprint_app_lib
  PUBLIC fetalprint_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Concurrent
  PRIVATE ZLIB::ZLIB fetalprint_warnings)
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

# The "How to make a print" page; its pictures are made by scripts/screenshot.sh (scripts/help_images.sh).
qt_add_resources(fetalprint_app_lib fetalprint_app_help
  PREFIX /help
  BASE ${PROJECT_SOURCE_DIR}/ui/help
  FILES
    ${PROJECT_SOURCE_DIR}/ui/help/how_to_print.html
    ${PROJECT_SOURCE_DIR}/ui/help/how_to_print_de.html
    ${PROJECT_SOURCE_DIR}/ui/help/threshold.png
    ${PROJECT_SOURCE_DIR}/ui/help/export.png)

# German (and later other languages): scripts/update_translations.sh refreshes the .ts, lrelease builds the .qm.
set(fetalprint_qm_files)
foreach(language de)
  set(ts ${PROJECT_SOURCE_DIR}/ui/translations/fetalprint_${language}.ts)
  set(qm ${CMAKE_CURRENT_BINARY_DIR}/fetalprint_${language}.qm)
  add_custom_command(OUTPUT ${qm} COMMAND ${FETALPRINT_LRELEASE} -silent ${ts} -qm ${qm} DEPENDS ${ts}
                     COMMENT "lrelease fetalprint_${language}.ts")
  list(APPEND fetalprint_qm_files ${qm})
endforeach()
qt_add_resources(fetalprint_app_lib fetalprint_app_i18n
  PREFIX /i18n
  BASE ${CMAKE_CURRENT_BINARY_DIR}
  FILES ${fetalprint_qm_files})

add_executable(fetalprint main.cpp)
target_link_libraries(fetalprint PRIVATE fetalprint_app_lib fetalprint_warnings)
target_compile_definitions(fetalprint PRIVATE FETALPRINT_VERSION="${PROJECT_VERSION}")

# Installation: the program, its desktop entry, icon and AppStream metadata in the usual places.
include(GNUInstallDirs)
install(TARGETS fetalprint RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/packaging/linux/org.fetalprint.FetalPrint.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/linux/org.fetalprint.FetalPrint.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/linux/org.fetalprint.FetalPrint.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
