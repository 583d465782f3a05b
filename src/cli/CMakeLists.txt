add_library(fetalprint_cli_options STATIC cli_options.cpp)
target_include_directories(fetalprint_cli_options PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fetalprint_cli_options PUBLIC fetalprint_core PRIVATE fetalprint_warnings)

add_executable(fetalprint-cli main.cpp)
target_link_libraries(fetalprint-cli PRIVATE fetalprint_cli_options fetalprint_core fetalprint_warnings)
if(FETALPRINT_BUILD_GL AND TARGET fetalprint_gpu_backend)
  # --backend gpu|auto: the compute-shader extractor on a headless EGL or OSMesa context.
  target_link_libraries(fetalprint-cli PRIVATE fetalprint_gpu_backend)
  target_compile_definitions(fetalprint-cli PRIVATE FETALPRINT_HAVE_GL)
endif()

include(GNUInstallDirs)
install(TARGETS fetalprint-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
