#pragma once
// Reading GE Voluson (Kretz) .vol files: the tagged items, the toroidal sample geometry of the grey (B-mode)
// volume, and its backward scan conversion onto a Cartesian grid in millimetres.
//
// Convention (one of two in public readers; pinned by the KretzReader handedness tests):
//   R = resolution × 1000 mm, r_i = (offset1 + i)·R, D = −offset2·R (the rotation-axis distance, either sign),
//   θ_j = θtable[j] − π/2, φ_k = φtable[k] − π/2 (angles centred on π/2, not on the table's midpoint),
//   x = r·sin θ,   y = −(r·cos θ − D)·sin φ,   z = D·(1 − cos φ) + r·cos θ·cos φ.
// So increasing θ moves towards +x, depth is +z, and increasing φ moves towards −y wherever the sweep radius
// r·cos θ − D is positive. The output Volume uses these x, y, z axes with an identity direction: it is
// right-handed and never mirrored. (The other public convention flips y, which mirrors the volume.)
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/progress.h"
#include "core/volume.h"
#include "core/io/volume_reader.h"

namespace fp {

/// What a .vol header says about its grey volume, plus the Cartesian grid it scan-converts to.
struct KretzGeometry {
    std::array<int64_t, 3> sample_dims{0, 0, 0};  ///< I radial samples, J θ lines, K φ planes (I fastest)
    bool cartesian = false;             ///< true: the file holds a Cartesian volume (0010,0022), no angles
    double cartesian_spacing_mm = 0.0;  ///< 0010,0022: read as metres when below 0.01, else as mm
    double resolution_mm = 0.0;         ///< R, the radial sample step
    double offset1 = 0.0;               ///< first sample radius, in units of R
    double offset2 = 0.0;               ///< minus the rotation-axis distance, in units of R
    std::vector<double> theta;          ///< J centred θ angles, radians, strictly monotonic
    std::vector<double> phi;            ///< K centred φ angles, radians, strictly monotonic
    std::array<double, 2> theta_range{0.0, 0.0};  ///< smallest and largest centred θ
    std::array<double, 2> phi_range{0.0, 0.0};    ///< smallest and largest centred φ
    std::array<int64_t, 3> output_dims{0, 0, 0};  ///< the Volume readKretz() returns
    std::array<double, 3> output_origin{0.0, 0.0, 0.0};  ///< mm; the fan's bounding-box minimum corner
    double output_spacing_mm = 0.0;
    int64_t frame_count = 1;  ///< 4D files: D600,0001 holds this many frames of I·J·K samples; else 1


    double firstRadiusMm() const { return offset1 * resolution_mm; }
    double axisDistanceMm() const { return -offset2 * resolution_mm; }  ///< D
};

/// Toroidal coordinates of a point: radius r in mm and the centred angles θ, φ in radians.
struct KretzPolar {
    double r = 0.0;
    double theta = 0.0;
    double phi = 0.0;
};

/// Maps toroidal coordinates to (x, y, z) mm by the formula above, for a rotation axis at distance axis_mm (D).
std::array<double, 3> kretzToCartesian(const KretzPolar& polar, double axis_mm);

/// Inverts kretzToCartesian on the fan's branch: r > 0, |θ| < π/2, |φ| < π/2.
/// Returns nullopt for points with no preimage on that branch (behind the probe, or on the plane z = D).
std::optional<KretzPolar> kretzFromCartesian(const std::array<double, 3>& xyz, double axis_mm);

/// Reads a .vol header (not its voxels) and computes the output grid at options.scan_conversion_spacing_mm.
/// Throws InputError (file, tag, reason) for a bad magic, truncated items, missing or malformed tags, a
/// wavelet-compressed file, 4D frames (D600,0001) that are not a whole number of I·J·K frames, an insane
/// geometry, or an output (or sample grid) above options.max_voxels.
KretzGeometry readKretzGeometry(const std::filesystem::path& path, const ReadOptions& options = {});

/// Scan-converts toroidal samples onto geometry's output grid: each output voxel is mapped back into
/// (r, θ, φ) and interpolated trilinearly between samples; voxels outside the fan are 0. Uses all cores.
/// geometry must come from readKretzGeometry() and not be Cartesian; samples.size() must be I·J·K.
/// Reports "scan conversion" per output slice; throws CancelledError when cancelled.
Volume scanConvertKretz(const KretzGeometry& geometry, std::span<const uint8_t> samples,
                        const Progress& progress = {});

/// Reads a .vol file's grey volume: a Cartesian file as is, a toroidal one scan-converted (see above).
/// A 4D file (D600,0001 holding frame_count frames) gives frame options.frame, or the sample-wise rounded mean
/// of options.average_frames frames from it; Volume::frames says which. A 3D file has one frame, D000,0001.
/// Throws InputError as readKretzGeometry() does, for a frame (or run of frames) the file does not hold, or
/// when the voxels cannot be read; CancelledError if cancelled.
Volume readKretz(const std::filesystem::path& path, const ReadOptions& options = {}, const Progress& progress = {});

/// Reads a whole Kretz file held in memory (e.g. embedded in a Voluson DICOM), exactly as readKretz() reads a file.
/// bytes must stay valid during the call; name stands for the file in error messages.
/// Throws InputError (file = name) as readKretz() does; CancelledError if cancelled.
Volume readKretzBytes(std::span<const uint8_t> bytes, const std::string& name, const ReadOptions& options = {},
                      const Progress& progress = {});

}  // namespace fp
