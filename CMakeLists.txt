cmake_minimum_required(VERSION 3.25)
project(FetalPrint VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# The default build keeps its debug information (for crash reports) but optimises as Release does: at -O2 the
# 300³ phantom's conversion took 0.556 s against 0.476 s at -O3 (median of 5, alternating).
foreach(language C CXX)
  string(REPLACE "-O2" "-O3" CMAKE_${language}_FLAGS_RELWITHDEBINFO "${CMAKE_${language}_FLAGS_RELWITHDEBINFO}")
endforeach()

option(FETALPRINT_WERROR "Treat warnings as errors" OFF)
option(FETALPRINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FETALPRINT_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(FETALPRINT_BUILD_TESTS "Build the tests" ON)
option(FETALPRINT_BUILD_BENCHMARKS "Build the Google Benchmark benchmarks" ON)
option(FETALPRINT_BUILD_APP "Build the Qt desktop application" ON)
option(FETALPRINT_BUILD_GL "Build the OpenGL compute-shader extractor (needs OSMesa)" ON)
option(FETALPRINT_DICOM_MODULE "Open GDCM from a module on the first DICOM file instead of linking it" ON)

add_library(fetalprint_warnings INTERFACE)
target_compile_options(fetalprint_warnings INTERFACE -Wall -Wextra -Wshadow $<$<BOOL:${FETALPRINT_WERROR}>:-Werror>)

if(FETALPRINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(FETALPRINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FETALPRINT_FUZZ needs clang: configure with CC=clang CXX=clang++")
  endif()
  # Coverage for libFuzzer in every library; the fuzz targets themselves link -fsanitize=fuzzer (fuzz/).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(ZLIB REQUIRED)
# Voluson .3dv/.4dv ZIP containers: the archive directory and inflate from Debian's libminizip-dev.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET minizip)
find_package(GDCM 3.0 REQUIRED CONFIG)  # DICOM reading (core, PRIVATE) and the tests' DICOM writer
find_package(Threads REQUIRED)
# meshoptimizer: the simplifier decimation was measured against; minizip (zlib's contrib): the 3MF zip package.
find_package(meshoptimizer REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MINIZIP REQUIRED IMPORTED_TARGET GLOBAL minizip)

add_subdirectory(src/core)
add_subdirectory(src/phantom)
if(FETALPRINT_BUILD_GL)
  add_subdirectory(src/gl)
endif()
add_subdirectory(src/cli)
add_subdirectory(src/tools)
if(FETALPRINT_BUILD_APP)
  add_subdirectory(src/app)  # after src/gl: exports use the compute-shader extractor when fetalprint_gl exists
endif()

# `cpack -G DEB` in the build folder makes a Debian package of what `cmake --install` installs.
set(CPACK_PACKAGE_NAME fetalprint)
set(CPACK_PACKAGE_VENDOR "FetalPrint")
set(CPACK_PACKAGE_CONTACT "FetalPrint <fetalprint@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Turns fetal 3D ultrasound scans into printable STL models")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-translations-l10n")  # Qt's own German strings for its dialogs
include(CPack)

if(FETALPRINT_FUZZ)
  add_subdirectory(fuzz)
endif()

if(FETALPRINT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(FETALPRINT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
