#pragma once
// The one volume type every reader produces and every stage consumes: uint8 voxels, x fastest.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/huge_page_allocator.h"

namespace fp {

/// How the file's sample values were mapped to uint8: stored = clamp(round((source - offset) * scale)).
/// For uint8 input the mapping is the identity (scale 1, offset 0). scale is negative when the reader inverted the
/// grey scale (DICOM MONOCHROME1, where the lowest value is white).
struct IntensityMapping {
    std::string source_type = "uint8";  ///< e.g. "uint8", "int16", "uint16 big endian", "float32"
    double offset = 0.0;                ///< source value that maps to 0
    double scale = 1.0;                 ///< uint8 steps per source unit
    int64_t non_finite_samples = 0;     ///< NaN or infinite float samples, stored as 0 (no data)
    bool identity() const { return offset == 0.0 && scale == 1.0; }
    /// The source value that maps to the given uint8 value (for translating thresholds).
    double toSource(double stored) const { return stored / scale + offset; }
};

/// Which of a file's volumes this is, for files holding several (GE Voluson 4D: one volume per time frame).
struct FrameSelection {
    int64_t count = 1;     ///< volumes (frames) in the file
    int64_t first = 0;     ///< the frame read (0-based), or the first of those averaged
    int64_t averaged = 1;  ///< consecutive frames averaged from first (1: a single frame)
};

/// What a container offered to choose from (a DICOM folder's series, an enhanced DICOM file's volumes): one line
/// per option, in the order ReadOptions picks them by index, and the one read. Empty when there was one option.
struct ChoiceList {
    std::vector<std::string> options;
    int64_t chosen = 0;  ///< index into options
};

/// A 3-D scalar volume in patient/scanner space. Voxel (i, j, k) sits at
/// origin + direction * (spacing ∘ (i, j, k)) millimetres, where direction's columns are the axis directions.
struct Volume {
    std::array<int64_t, 3> dims{0, 0, 0};
    std::array<double, 3> spacing{1.0, 1.0, 1.0};  ///< mm, each > 0
    std::array<double, 3> origin{0.0, 0.0, 0.0};   ///< mm
    std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< row-major 3×3; column a = axis a
    LargeVector<uint8_t> voxels;  ///< dims[0] * dims[1] * dims[2] values, x fastest, then y, then z
    IntensityMapping mapping;
    FrameSelection frames;
    ChoiceList series;   ///< the series of a DICOM folder or archive (ReadOptions::series, series_uid)
    ChoiceList volumes;  ///< the volumes of an enhanced multi-frame DICOM file (ReadOptions::volume)
    /// What the reader decided that the user should know, one line each (e.g. which DICOM series of several it
    /// read, the spacing it derived), for `info` and the app's status. Empty for most files.
    std::vector<std::string> notes;

    int64_t voxelCount() const { return dims[0] * dims[1] * dims[2]; }
    size_t index(int64_t x, int64_t y, int64_t z) const
    {
        return static_cast<size_t>((z * dims[1] + y) * dims[0] + x);
    }
    uint8_t at(int64_t x, int64_t y, int64_t z) const { return voxels[index(x, y, z)]; }
    /// Position in mm of a (possibly fractional) voxel index.
    std::array<double, 3> toPhysical(double i, double j, double k) const;
    /// True when the direction matrix (times spacing signs) mirrors space (negative determinant).
    bool mirrored() const;
};

}  // namespace fp
