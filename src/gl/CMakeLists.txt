# The GL module: compute-shader surface extraction over an injected GL loader (fetalprint_gl, which links no GL
# implementation), headless contexts in their own small libraries (fetalprint_osmesa, fetalprint_egl), and the
# backend chooser for the command line (fetalprint_gpu_backend). Sources listed explicitly.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(EGL IMPORTED_TARGET egl)
if(NOT OSMESA_FOUND AND FETALPRINT_BUILD_TESTS)
  message(FATAL_ERROR "The GL tests run through OSMesa: install libosmesa6-dev, or configure with "
                      "-DFETALPRINT_BUILD_TESTS=OFF (GPU machines) or -DFETALPRINT_BUILD_GL=OFF")
endif()
find_path(FETALPRINT_GLCOREARB_DIR GL/glcorearb.h REQUIRED)

# Build-time generators: the GLSL tetrahedron tables from core/mesh/tetrahedra_table.h, and the embedded shaders.
add_executable(fetalprint_generate_tet_tables generate_tet_tables.cpp)
target_include_directories(fetalprint_generate_tet_tables PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fetalprint_generate_tet_tables PRIVATE fetalprint_warnings)

add_executable(fetalprint_embed_shaders embed_shaders.cpp)
target_link_libraries(fetalprint_embed_shaders PRIVATE fetalprint_warnings)

set(FETALPRINT_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
set(FETALPRINT_GENERATED_SHADER_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(FETALPRINT_COMPUTE_SHADERS
  ${FETALPRINT_SHADER_DIR}/classify_rows.comp
  ${FETALPRINT_SHADER_DIR}/scan_blocks.comp
  ${FETALPRINT_SHADER_DIR}/scan_add_block_sums.comp
  ${FETALPRINT_SHADER_DIR}/emit_rows.comp
)
set(FETALPRINT_SHADER_INCLUDES ${FETALPRINT_SHADER_DIR}/cell_grid.glsl)

add_custom_command(
  OUTPUT ${FETALPRINT_GENERATED_SHADER_DIR}/tet_tables.glsl
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FETALPRINT_GENERATED_SHADER_DIR}
  COMMAND fetalprint_generate_tet_tables ${FETALPRINT_GENERATED_SHADER_DIR}/tet_tables.glsl
  DEPENDS fetalprint_generate_tet_tables ${PROJECT_SOURCE_DIR}/src/core/mesh/tetrahedra_table.h
  COMMENT "Generating tet_tables.glsl from src/core/mesh/tetrahedra_table.h"
  VERBATIM)

add_custom_command(
  OUTPUT ${FETALPRINT_GENERATED_SHADER_DIR}/shader_sources.cpp
  COMMAND fetalprint_embed_shaders ${FETALPRINT_GENERATED_SHADER_DIR}/shader_sources.cpp
          -I ${FETALPRINT_SHADER_DIR} -I ${FETALPRINT_GENERATED_SHADER_DIR} ${FETALPRINT_COMPUTE_SHADERS}
  DEPENDS fetalprint_embed_shaders ${FETALPRINT_COMPUTE_SHADERS} ${FETALPRINT_SHADER_INCLUDES}
          ${FETALPRINT_GENERATED_SHADER_DIR}/tet_tables.glsl
  COMMENT "Embedding shaders/*.comp"
  VERBATIM)

add_library(fetalprint_gl STATIC
  gl_error.cpp
  gl_functions.cpp
  gl_buffer.cpp
  shader_program.cpp
  gpu_marching_tetrahedra.cpp
  extractor_policy.cpp
  ${FETALPRINT_GENERATED_SHADER_DIR}/shader_sources.cpp
)
target_include_directories(fetalprint_gl PUBLIC ${PROJECT_SOURCE_DIR}/src ${FETALPRINT_GLCOREARB_DIR})
target_link_libraries(fetalprint_gl PUBLIC fetalprint_core PRIVATE fetalprint_warnings)

set(FETALPRINT_GPU_BACKEND_LIBS "")
if(OSMESA_FOUND)
  # Headers only: libOSMesa is opened with dlopen on first use (osmesa_context.cpp), so that binaries which never
  # make an OSMesa context (the command line on the CPU) do not load it and libLLVM at start-up.
  add_library(fetalprint_osmesa STATIC osmesa_context.cpp)
  target_include_directories(fetalprint_osmesa PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_link_libraries(fetalprint_osmesa PUBLIC fetalprint_gl ${CMAKE_DL_LIBS} PRIVATE fetalprint_warnings)
  list(APPEND FETALPRINT_GPU_BACKEND_LIBS fetalprint_osmesa)
endif()
if(EGL_FOUND)
  add_library(fetalprint_egl STATIC egl_context.cpp)
  target_link_libraries(fetalprint_egl PUBLIC fetalprint_gl PRIVATE PkgConfig::EGL fetalprint_warnings)
  list(APPEND FETALPRINT_GPU_BACKEND_LIBS fetalprint_egl)
endif()

add_library(fetalprint_gpu_backend STATIC gpu_backend.cpp)
target_link_libraries(fetalprint_gpu_backend PUBLIC fetalprint_gl PRIVATE ${FETALPRINT_GPU_BACKEND_LIBS} fetalprint_warnings)
target_compile_definitions(fetalprint_gpu_backend PRIVATE $<$<BOOL:${EGL_FOUND}>:FETALPRINT_HAVE_EGL>
                                                   $<$<BOOL:${OSMESA_FOUND}>:FETALPRINT_HAVE_OSMESA>)
