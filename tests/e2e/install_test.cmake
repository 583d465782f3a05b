# Installs the build into a temporary root (DESTDIR), checks the desktop entry, icon and AppStream metadata are
# where desktops look for them, and starts the installed `fetalprint --version`; then builds the .deb with CPack,
# unpacks it (dpkg -x) and starts the packaged program the same way.
# With DICOM_MODULE (its path under the prefix), also that the DICOM module is installed and the installed
# command line reads a DICOM file (SOURCE_DIR's fuzz seed) through it.
#   cmake -DBUILD_DIR=... -DWORK_DIR=... -DVERSION=... [-DDICOM_MODULE=... -DSOURCE_DIR=...] -P install_test.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
set(root "${WORK_DIR}/root")

function(expect_version program)
  execute_process(COMMAND "${program}" --version RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "FetalPrint ${VERSION}")
    message(FATAL_ERROR "${program} --version: exit ${rc}, printed '${out}' '${err}'")
  endif()
endfunction()

function(expect_installed prefix)
  foreach(path bin/fetalprint bin/fetalprint-cli
               share/applications/org.fetalprint.FetalPrint.desktop
               share/icons/hicolor/scalable/apps/org.fetalprint.FetalPrint.svg
               share/metainfo/org.fetalprint.FetalPrint.metainfo.xml)
    if(NOT EXISTS "${prefix}/${path}")
      message(FATAL_ERROR "not installed: ${prefix}/${path}")
    endif()
  endforeach()
  if(DICOM_MODULE)
    if(NOT EXISTS "${prefix}/${DICOM_MODULE}")
      message(FATAL_ERROR "not installed: ${prefix}/${DICOM_MODULE}")
    endif()
    execute_process(COMMAND "${prefix}/bin/fetalprint-cli" info "${SOURCE_DIR}/fuzz/corpus/dicom/enhanced-mr"
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR NOT out MATCHES "dimensions: 4 x 3 x 2 voxels")
      message(FATAL_ERROR "${prefix}/bin/fetalprint-cli info on a DICOM file: exit ${rc}, printed '${out}' '${err}'")
    endif()
  endif()
endfunction()

set(ENV{DESTDIR} "${root}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix /usr RESULT_VARIABLE rc)
unset(ENV{DESTDIR})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
expect_installed("${root}/usr")
expect_version("${root}/usr/bin/fetalprint")

find_program(APPSTREAMCLI appstreamcli)
if(APPSTREAMCLI)
  execute_process(COMMAND "${APPSTREAMCLI}" validate --no-net --pedantic
                          "${root}/usr/share/metainfo/org.fetalprint.FetalPrint.metainfo.xml"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "appstreamcli validate: ${out}")
  endif()
endif()
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
if(DESKTOP_FILE_VALIDATE)
  execute_process(COMMAND "${DESKTOP_FILE_VALIDATE}" "${root}/usr/share/applications/org.fetalprint.FetalPrint.desktop"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "desktop-file-validate: ${out}")
  endif()
endif()

find_program(DPKG dpkg)
find_program(CPACK cpack HINTS "${CMAKE_COMMAND}/..")
if(NOT DPKG OR NOT CPACK)
  message(STATUS "dpkg or cpack missing: the .deb is not tested")
  return()
endif()
execute_process(COMMAND "${CPACK}" -G DEB -B "${WORK_DIR}/deb" --config "${BUILD_DIR}/CPackConfig.cmake"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
file(GLOB debs "${WORK_DIR}/deb/*.deb")
if(NOT rc EQUAL 0 OR NOT debs)
  message(FATAL_ERROR "cpack -G DEB failed: ${out}")
endif()
list(GET debs 0 deb)
execute_process(COMMAND "${DPKG}" -x "${deb}" "${WORK_DIR}/unpacked" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "dpkg -x ${deb} failed")
endif()
expect_installed("${WORK_DIR}/unpacked/usr")
expect_version("${WORK_DIR}/unpacked/usr/bin/fetalprint")
execute_process(COMMAND "${DPKG}" --info "${deb}" OUTPUT_VARIABLE info)
if(NOT info MATCHES "Depends:.*libqt6widgets6")
  message(FATAL_ERROR "the .deb does not depend on Qt: ${info}")
endif()
message(STATUS "installed and packaged: ${deb}")
