# libFuzzer targets, one per reader plus the STL reader (FETALPRINT_FUZZ=ON, clang only). The whole tree is
# compiled with coverage, ASan and UBSan (top-level CMakeLists.txt); scripts/fuzz.sh builds and runs these.
add_library(fetalprint_fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(fetalprint_fuzz_support PUBLIC fetalprint_core PRIVATE fetalprint_warnings)

set(FETALPRINT_FUZZ_TARGETS fuzz_metaimage fuzz_nrrd fuzz_nifti fuzz_kretz fuzz_zip fuzz_dicom fuzz_stl)
foreach(target IN LISTS FETALPRINT_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE fetalprint_fuzz_support fetalprint_core ZLIB::ZLIB fetalprint_warnings)
endforeach()
add_custom_target(fetalprint_fuzz DEPENDS ${FETALPRINT_FUZZ_TARGETS})
