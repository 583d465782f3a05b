#pragma once
// The DICOM toolkit's half of dicom_file.h: a file's attributes and its decoded pixels, by GDCM. Built as a module
// of its own (libfetalprint_dicom.so) that dicom_file.cpp opens on the first DICOM file, so that a process that
// reads no DICOM never loads GDCM: its dictionary and libraries cost every process ~25 ms and ~13 MB at start.
// With FETALPRINT_DICOM_MODULE off (the fuzz build), it is linked into the core instead.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/io/dicom_file.h"

namespace fp {

/// parseDicomFile() and decodeDicomPixels() themselves (see dicom_file.h).
DicomFile toolkitParseDicomFile(std::span<const uint8_t> bytes, const std::string& name);
DicomPixels toolkitDecodeDicomPixels(std::span<const uint8_t> bytes, const DicomFile& file);

/// An InputError's parts as the module hands them back (no exception crosses the module's edge), or out of memory.
struct DicomToolkitError {
    std::string file, field, reason;
    bool out_of_memory = false;
};

/// Bumped whenever DicomFile, DicomPixels or DicomToolkitError change: a module of another version is refused.
constexpr int kDicomToolkitVersion = 1;

}  // namespace fp

// The module's entry points (C names, C++ types: the module and the program are one build).
extern "C" {
int fetalprint_dicom_toolkit_version();
bool fetalprint_dicom_parse(const uint8_t* data, size_t size, const std::string* name, fp::DicomFile* out,
                            fp::DicomToolkitError* error);
bool fetalprint_dicom_decode(const uint8_t* data, size_t size, const fp::DicomFile* file, fp::DicomPixels* out,
                             fp::DicomToolkitError* error);
}
