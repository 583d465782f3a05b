#include "core/io/dicom_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/io/dicom_file.h"
#include "core/io/dicom_structure.h"
#include "core/io/header_text.h"
#include "core/io/kretz_reader.h"
#include "core/io/sample_conversion.h"
#include "core/io/slice_stack.h"

namespace fp {
namespace {

const char* const kPixelField = "PixelData (7FE0,0010)";
const char* const kVolusonHint =
    "export the volume from the scanner as 3D/4D (Voluson: save the 3D/4D volume data as a .vol file or as a "
    "3D DICOM with the volume, not a screen capture or a 2D image)";

std::string formatNumber(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

// "[0] a; [1] b": options with the index that chooses each.
std::string listChoices(const std::vector<std::string>& labels)
{
    std::string text;
    for (size_t i = 0; i < labels.size(); ++i) text += (i > 0 ? "; " : "") + ("[" + std::to_string(i) + "] ") + labels[i];
    return text;
}

// A volume choice for something that holds one volume: only index 0 is valid.
void checkSingleVolume(const std::string& name, const ReadOptions& options)
{
    if (options.volume.value_or(0) != 0)
        throw InputError(name, "volume",
                         "there is no volume " + std::to_string(*options.volume) +
                             ": this holds one volume (volumes are chosen among those of an enhanced multi-frame file)");
}

bool isUltrasound(const DicomFile& file)
{
    const std::string& uid = file.sop_class_uid;
    return file.modality == "US" || uid == "1.2.840.10008.5.1.4.1.1.6.1" || uid == "1.2.840.10008.5.1.4.1.1.3.1" ||
           uid == "1.2.840.10008.5.1.4.1.1.6" || uid == "1.2.840.10008.5.1.4.1.1.3";
}

// Why this file cannot give a grey volume (slice or enhanced), or nullopt when it can.
std::optional<InputError> refusal(const DicomFile& file)
{
    if (file.dicomdir)
        return InputError(file.name, "",
                          "this is a DICOMDIR (the index of a disc or folder), not an image: open the folder that "
                          "holds the image files");
    if (file.rows == 0 || file.columns == 0) {
        return InputError(file.name, "SOPClassUID (0008,0016)",
                          "this DICOM file holds no image (" + file.sop_class_name +
                              (file.modality.empty() ? "" : ", modality " + file.modality) +
                              "): FetalPrint reads CT, MR and 3D ultrasound volumes");
    }
    if (!file.has_pixel_data)
        return InputError(file.name, kPixelField, "is missing: the file describes an image but holds no pixels");
    if (!file.enhanced && isUltrasound(file)) {
        if (file.frames > 1)
            return InputError(file.name, "NumberOfFrames (0028,0008)",
                              "a 2D cine loop (" + std::to_string(file.frames) +
                                  " frames over time), not a 3D volume: " + kVolusonHint);
        return InputError(file.name, "SOPClassUID (0008,0016)", std::string("a 2D picture, not a 3D volume: ") + kVolusonHint);
    }
    if (file.samples_per_pixel != 1 || file.photometric == "PALETTE COLOR")
        return InputError(file.name, "PhotometricInterpretation (0028,0004)",
                          "a colour picture (" + file.photometric + ", " + std::to_string(file.samples_per_pixel) +
                              " samples per pixel), not a grey-scale volume: " + kVolusonHint);
    if (!file.enhanced && file.frames > 1)
        return InputError(file.name, "NumberOfFrames (0028,0008)",
                          std::to_string(file.frames) +
                              " frames without per-frame positions (frames over time?), not a 3D volume: FetalPrint "
                              "reads enhanced multi-frame files and folders of slices");
    return std::nullopt;
}

std::array<double, 2> pixelSpacingOf(const DicomFrame& frame, const std::string& name)
{
    if (!frame.pixel_spacing)
        throw InputError(name, "PixelSpacing (0028,0030)", "is missing: the pixel size is unknown");
    const auto spacing = *frame.pixel_spacing;
    if (!(spacing[0] > 0.0) || !(spacing[1] > 0.0))
        throw InputError(name, "PixelSpacing (0028,0030)", "must be two positive numbers");
    return spacing;
}

// One slice of the volume to build: its frame attributes and where its pixels come from.
struct SliceRef {
    const DicomFile* file = nullptr;
    int64_t frame_index = 0;  // within its file
    DicomFrame frame;
    std::string name;
};

// The rescale every slice shares, or nullopt when they differ (then each slice is rescaled to float32).
std::optional<std::pair<double, double>> commonRescale(const std::vector<SliceRef>& slices)
{
    const auto first = std::make_pair(slices.front().frame.slope, slices.front().frame.intercept);
    for (const SliceRef& s : slices) {
        if (s.frame.slope != first.first || s.frame.intercept != first.second) return std::nullopt;
    }
    return first;
}

template <typename T>
void rescaleToFloat(const uint8_t* source, size_t count, double slope, double intercept, float* out)
{
    for (size_t i = 0; i < count; ++i) {
        T v;
        std::memcpy(&v, source + i * sizeof(T), sizeof(T));
        out[i] = static_cast<float>(slope * static_cast<double>(v) + intercept);
    }
}

void rescaleSlice(SampleType type, const uint8_t* source, size_t count, double slope, double intercept, float* out)
{
    switch (type) {
    case SampleType::UInt8: rescaleToFloat<uint8_t>(source, count, slope, intercept, out); break;
    case SampleType::Int8: rescaleToFloat<int8_t>(source, count, slope, intercept, out); break;
    case SampleType::UInt16: rescaleToFloat<uint16_t>(source, count, slope, intercept, out); break;
    case SampleType::Int16: rescaleToFloat<int16_t>(source, count, slope, intercept, out); break;
    case SampleType::UInt32: rescaleToFloat<uint32_t>(source, count, slope, intercept, out); break;
    case SampleType::Int32: rescaleToFloat<int32_t>(source, count, slope, intercept, out); break;
    case SampleType::Float32: rescaleToFloat<float>(source, count, slope, intercept, out); break;
    case SampleType::Float64: rescaleToFloat<double>(source, count, slope, intercept, out); break;
    }
}

// Stacks the slices, fetches their pixels in stack order and converts them. fetch(slice) returns the slice's
// decoded samples (rows x columns of `type`; type is set by the first call).
Volume buildVolume(std::vector<SliceRef> slices, const std::string& file, const ReadOptions& options,
                   const Progress& progress, const std::function<DicomPixels(const SliceRef&)>& fetch)
{
    std::vector<SlicePlane> planes;
    planes.reserve(slices.size());
    for (const SliceRef& s : slices) {
        if (!s.frame.position || !s.frame.orientation)
            throw InputError(file, s.frame.position ? "ImageOrientationPatient (0020,0037)" : "ImagePositionPatient (0020,0032)",
                             "is missing for " + s.name + ": the slice positions are unknown");
        planes.push_back({*s.frame.position, *s.frame.orientation, s.name});
    }
    const SliceStack stack = stackSlices(planes, file);
    const auto pixel_spacing = pixelSpacingOf(slices.front().frame, slices.front().name);
    for (const SliceRef& s : slices) {
        const auto spacing = pixelSpacingOf(s.frame, s.name);
        if (std::abs(spacing[0] - pixel_spacing[0]) > 1e-4 * pixel_spacing[0] ||
            std::abs(spacing[1] - pixel_spacing[1]) > 1e-4 * pixel_spacing[1])
            throw InputError(file, "PixelSpacing (0028,0030)", s.name + " has a different pixel size from " + slices.front().name);
        if (s.file->rows != slices.front().file->rows || s.file->columns != slices.front().file->columns)
            throw InputError(file, "Rows (0028,0010)", s.name + " has a different image size from " + slices.front().name);
        if (!std::isfinite(s.frame.slope) || s.frame.slope == 0.0)
            throw InputError(s.file->name, "RescaleSlope (0028,1053)", "must be a finite, non-zero number");
        if ((s.file->photometric == "MONOCHROME1") != (slices.front().file->photometric == "MONOCHROME1"))
            throw InputError(file, "PhotometricInterpretation (0028,0004)",
                             s.name + " is " + quoteForMessage(s.file->photometric) + " but " + slices.front().name +
                                 " is " + quoteForMessage(slices.front().file->photometric) +
                                 ": one grey scale is inverted and the other not");
    }
    const bool monochrome1 = slices.front().file->photometric == "MONOCHROME1";

    Volume volume;
    const int64_t columns = slices.front().file->columns;
    const int64_t rows = slices.front().file->rows;
    volume.dims = {columns, rows, static_cast<int64_t>(slices.size())};
    const int64_t voxels = checkedVoxelCount(volume.dims, options.max_voxels, file, "Rows (0028,0010)");
    volume.spacing = {pixel_spacing[1], pixel_spacing[0], stack.slice_spacing};
    volume.origin = stack.origin;
    volume.direction = stack.direction;

    const auto rescale = commonRescale(slices);
    const size_t slice_samples = static_cast<size_t>(columns * rows);
    LargeVector<uint8_t> samples;  // resize() leaves it unset: every slice is written in whole below
    SampleType type = SampleType::UInt8;
    for (size_t k = 0; k < stack.order.size(); ++k) {
        progress.report("read", 0.25 + 0.25 * static_cast<double>(k) / static_cast<double>(stack.order.size()));
        const SliceRef& slice = slices[stack.order[k]];
        DicomPixels pixels = fetch(slice);
        if (k == 0) {
            type = pixels.type;
            const size_t out_size = rescale ? sampleSize(type) : sizeof(float);
            samples.resize(checkedByteCount(voxels, out_size, file, "Rows (0028,0010)"));
        } else if (pixels.type != type) {
            throw InputError(file, "BitsAllocated (0028,0100)", slice.name + " stores its samples differently from the first slice");
        }
        const size_t slice_bytes = slice_samples * sampleSize(type);
        const uint8_t* source = pixels.bytes.data() + static_cast<size_t>(slice.frame_index) * slice_bytes;
        if (rescale) {
            std::memcpy(samples.data() + k * slice_bytes, source, slice_bytes);
        } else {
            rescaleSlice(type, source, slice_samples, slice.frame.slope, slice.frame.intercept,
                         reinterpret_cast<float*>(samples.data()) + k * slice_samples);
        }
    }

    SampleFormat format;
    format.type = rescale ? type : SampleType::Float32;
    format.invert = monochrome1;
    if (rescale) {
        format.slope = rescale->first;
        format.intercept = rescale->second;
    }
    ConvertedSamples converted = convertSamples(std::move(samples), format, progress);
    volume.voxels = std::move(converted.voxels);
    volume.mapping = std::move(converted.mapping);
    if (!rescale) volume.mapping.source_type = std::string(sampleTypeName(type)) + " rescaled per slice";

    const DicomFile& first = *slices[stack.order.front()].file;
    volume.notes.push_back("transfer syntax: " + first.transfer_syntax_name + " (" + first.transfer_syntax + ")");
    volume.notes.push_back("slice spacing " + formatNumber(stack.slice_spacing) +
                           " mm, from ImagePositionPatient along the slice normal (not SliceThickness); gaps within " +
                           formatNumber(stack.spacing_spread) + " mm of it");
    volume.notes.push_back(rescale ? "rescale: value = " + formatNumber(rescale->first) + " * stored + " +
                                         formatNumber(rescale->second) + " (RescaleSlope, RescaleIntercept)"
                                   : std::string("rescale: a different RescaleSlope/Intercept per slice, each applied"));
    if (type == SampleType::Float32 || type == SampleType::Float64) {
        std::string line = pixelDataField(first) + ": " + sampleTypeName(type) +
                           " samples, their finite range mapped linearly to 0-255 as integer samples are";
        if (volume.mapping.non_finite_samples > 0)
            line += "; " + std::to_string(volume.mapping.non_finite_samples) +
                    " NaN or infinite samples read as 0 (no data), e.g. in " + first.name;
        volume.notes.push_back(line);
    }
    if (monochrome1)
        volume.notes.push_back("MONOCHROME1 (the lowest value is white): the grey scale is inverted after the rescale, "
                               "over the range mapped to 0-255, so bright is high signal as in MONOCHROME2 (file value " +
                               formatNumber(volume.mapping.toSource(255)) + " -> 255, " +
                               formatNumber(volume.mapping.toSource(0)) + " -> 0)");
    volume.notes.push_back("coordinates: DICOM patient frame LPS (+x left, +y posterior, +z head); first slice at " +
                           formatNumber(stack.origin[0]) + " " + formatNumber(stack.origin[1]) + " " +
                           formatNumber(stack.origin[2]) + " mm");
    return volume;
}

// ---- Voluson --------------------------------------------------------------------------------------------------

// Hands the Kretz file a Voluson DICOM carries to the Kretz reader; errors name the DICOM file and the private tag.
Volume readVolusonDicom(const DicomFile& file, const ReadOptions& options, const Progress& progress)
{
    checkSingleVolume(file.name, options);
    Volume volume;
    try {
        volume = readKretzBytes(file.kretz, file.name, options, progress);
    } catch (const InputError& error) {
        throw InputError(file.name, "Kretz data (7FE1,1101)" + (error.field().empty() ? "" : " " + error.field()),
                         error.reason());
    }
    volume.notes.insert(volume.notes.begin(),
                        "Voluson 3D DICOM: read the Kretz volume (" + std::to_string(file.kretz.size()) +
                            " bytes) in private tag (7FE1,1101), creator KRETZ_US");
    return volume;
}

// ---- enhanced multi-frame -------------------------------------------------------------------------------------

// Splits the frames into volumes: by stack and time point, then by repeat of a position within one.
std::vector<std::vector<int64_t>> framesByVolume(const DicomFile& file)
{
    std::map<std::pair<std::string, int64_t>, size_t> group_of;
    std::vector<std::vector<int64_t>> groups;
    for (int64_t i = 0; i < static_cast<int64_t>(file.per_frame.size()); ++i) {
        const DicomFrame& f = file.per_frame[static_cast<size_t>(i)];
        const auto key = std::make_pair(f.stack_id, f.temporal_index);
        auto [it, added] = group_of.try_emplace(key, groups.size());
        if (added) groups.emplace_back();
        groups[it->second].push_back(i);
    }
    std::vector<std::vector<int64_t>> volumes;
    for (const auto& group : groups) {
        std::vector<std::vector<int64_t>> split;
        std::vector<std::pair<std::array<double, 3>, size_t>> seen;  // position, times seen
        for (int64_t i : group) {
            const auto& position = file.per_frame[static_cast<size_t>(i)].position;
            size_t repeat = 0;
            if (position) {
                auto it = std::find_if(seen.begin(), seen.end(), [&](const auto& s) {
                    return std::abs(s.first[0] - (*position)[0]) + std::abs(s.first[1] - (*position)[1]) +
                               std::abs(s.first[2] - (*position)[2]) < 1e-3;
                });
                if (it == seen.end()) {
                    seen.emplace_back(*position, 1);
                } else {
                    repeat = it->second++;
                }
            }
            if (repeat >= split.size()) split.resize(repeat + 1);
            split[repeat].push_back(i);
        }
        for (auto& s : split) volumes.push_back(std::move(s));
    }
    return volumes;
}

// "4 frames, stack "1", time point 2" for one of an enhanced file's volumes.
std::string enhancedVolumeLabel(const DicomFile& file, const std::vector<int64_t>& frames)
{
    std::string label = std::to_string(frames.size()) + (frames.size() == 1 ? " frame" : " frames");
    const DicomFrame& f = file.per_frame[static_cast<size_t>(frames.front())];
    if (!f.stack_id.empty()) label += ", stack " + quoteForMessage(f.stack_id);
    if (f.temporal_index > 0) label += ", time point " + std::to_string(f.temporal_index);
    return label;
}

Volume readEnhanced(const DicomFile& file, std::span<const uint8_t> bytes, const ReadOptions& options,
                    const Progress& progress)
{
    const auto volumes = framesByVolume(file);
    std::vector<std::string> labels;
    for (const auto& frames : volumes) labels.push_back(enhancedVolumeLabel(file, frames));
    size_t chosen = 0;
    if (options.volume) {
        if (*options.volume < 0 || *options.volume >= static_cast<int64_t>(volumes.size()))
            throw InputError(file.name, "volume",
                             "there is no volume " + std::to_string(*options.volume) + "; the file holds " +
                                 std::to_string(volumes.size()) + (volumes.size() == 1 ? " volume: " : " volumes: ") +
                                 listChoices(labels));
        chosen = static_cast<size_t>(*options.volume);
    } else {
        for (size_t v = 1; v < volumes.size(); ++v) {
            if (volumes[v].size() > volumes[chosen].size()) chosen = v;
        }
    }
    checkedVoxelCount({file.columns, file.rows, file.frames}, options.max_voxels, file.name, "NumberOfFrames (0028,0008)");
    std::vector<SliceRef> slices;
    for (int64_t i : volumes[chosen]) {
        slices.push_back({&file, i, file.per_frame[static_cast<size_t>(i)], "frame " + std::to_string(i + 1)});
    }
    std::optional<DicomPixels> decoded;
    Volume volume = buildVolume(std::move(slices), file.name, options, progress, [&](const SliceRef&) {
        if (!decoded) decoded = decodeDicomPixels(bytes, file);
        return *decoded;
    });
    std::string line = "enhanced multi-frame (" + file.sop_class_name + "): " + std::to_string(file.frames) + " frames";
    if (volumes.size() > 1) {
        line += " in " + std::to_string(volumes.size()) + " volumes (stacks, time points or repeats); read volume [" +
                std::to_string(chosen) + "] (" + labels[chosen] + ")" +
                (options.volume ? " as chosen" : ", the one with the most frames") + "; the others:";
        for (size_t v = 0; v < volumes.size(); ++v) {
            if (v != chosen) line += " [" + std::to_string(v) + "] (" + labels[v] + ")";
        }
        volume.volumes.options = labels;
        volume.volumes.chosen = static_cast<int64_t>(chosen);
    } else {
        line += ", one volume";
    }
    volume.notes.insert(volume.notes.begin(), line);
    return volume;
}

// ---- folders and other sets of files --------------------------------------------------------------------------

bool hasMagic(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    char head[132] = {};
    in.read(head, sizeof head);
    return in.gcount() == sizeof head && std::memcmp(head + 128, "DICM", 4) == 0;
}

// One volume the set offers: a classic series (its slices) or one multi-frame file (enhanced or Voluson).
struct Candidate {
    std::string uid;
    std::vector<size_t> files;  // indices into the parsed files
    bool multi_frame = false;
};

std::string seriesLabel(const DicomFile& file, size_t count)
{
    std::string label = "series";
    if (file.series_number != 0) label += " " + std::to_string(file.series_number);
    if (!file.series_description.empty()) label += " " + quoteForMessage(file.series_description);
    if (!file.modality.empty()) label += " (" + file.modality + ")";
    return label + ", " + std::to_string(count) + (count == 1 ? " slice" : " slices");
}

std::string candidateLabel(const Candidate& candidate, const std::vector<DicomFile>& files)
{
    const DicomFile& first = files[candidate.files.front()];
    std::string label;
    if (!candidate.multi_frame) {
        label = seriesLabel(first, candidate.files.size());
    } else {
        label = "series";
        if (first.series_number != 0) label += " " + std::to_string(first.series_number);
        if (!first.series_description.empty()) label += " " + quoteForMessage(first.series_description);
        if (!first.modality.empty()) label += " (" + first.modality + ")";
        label += ", " + std::string(first.kretz.empty() ? "multi-frame file " : "Voluson 3D DICOM ") +
                 std::filesystem::path(first.name).filename().string();
        if (first.kretz.empty()) label += " (" + std::to_string(first.frames) + " frames)";
    }
    return label + ", UID " + (candidate.uid.empty() ? std::string("(none)") : candidate.uid);
}


// The candidate options.series / series_uid asks for (0 when neither is set).
size_t chooseCandidate(const std::vector<std::string>& labels, const std::vector<Candidate>& candidates,
                       const std::string& set_name, const ReadOptions& options)
{
    const std::string count = std::to_string(candidates.size()) + " series: ";
    if (!options.series_uid.empty()) {
        for (size_t i = 0; i < candidates.size(); ++i)
            if (candidates[i].uid == options.series_uid) return i;
        throw InputError(set_name, "series", "no series has the UID " + quoteForMessage(options.series_uid) +
                                                 "; there are " + count + listChoices(labels));
    }
    const int64_t index = options.series.value_or(0);
    if (index < 0 || index >= static_cast<int64_t>(candidates.size()))
        throw InputError(set_name, "series", "there is no series " + std::to_string(index) + "; there are " + count +
                                                 listChoices(labels));
    return static_cast<size_t>(index);
}

// Parses each DICOM file of the set, groups them into candidates and reads the one chosen.
// kind names the set in notes ("folder", "ZIP archive"); empty_extra follows "no DICOM image files in this KIND".
Volume readSet(const std::string& set_name, const std::vector<DicomSource>& sources, int64_t non_dicom,
               const std::string& only_series, const std::string& kind, const std::string& empty_extra,
               const ReadOptions& options, const Progress& progress)
{
    std::vector<DicomFile> files;
    std::vector<const DicomSource*> source_of;
    std::vector<InputError> refused;
    for (size_t i = 0; i < sources.size(); ++i) {
        progress.report("read", 0.25 * static_cast<double>(i) / static_cast<double>(sources.size()));
        DicomFile file = parseDicomFile(sources[i].load(), sources[i].name);
        if (!only_series.empty() && file.series_uid != only_series) continue;
        // A Voluson file also carries a 2D screenshot, which refusal() would refuse: its Kretz volume is read.
        if (auto why = file.kretz.empty() ? refusal(file) : std::nullopt) {
            refused.push_back(*why);
            continue;
        }
        files.push_back(std::move(file));
        source_of.push_back(&sources[i]);
    }

    // Classic slices group by series; enhanced and Voluson files are volumes of their own. Listed: series of two
    // or more slices (most first), then multi-frame files (in name order), then single slices.
    std::vector<Candidate> series;
    std::vector<Candidate> multi_frame;
    for (size_t i = 0; i < files.size(); ++i) {
        if (files[i].enhanced || !files[i].kretz.empty()) {
            multi_frame.push_back({files[i].series_uid, {i}, true});
            continue;
        }
        auto it = std::find_if(series.begin(), series.end(), [&](const Candidate& s) { return s.uid == files[i].series_uid; });
        if (it == series.end()) {
            series.push_back({files[i].series_uid, {}, false});
            it = series.end() - 1;
        }
        it->files.push_back(i);
    }
    std::stable_sort(series.begin(), series.end(),
                     [](const Candidate& a, const Candidate& b) { return a.files.size() > b.files.size(); });
    std::vector<Candidate> candidates;
    for (const Candidate& s : series)
        if (s.files.size() >= 2) candidates.push_back(s);
    candidates.insert(candidates.end(), multi_frame.begin(), multi_frame.end());
    for (const Candidate& s : series)
        if (s.files.size() < 2) candidates.push_back(s);
    if (candidates.empty()) {
        if (!refused.empty()) throw refused.front();
        throw InputError(set_name, "", "no DICOM image files in this " + kind + empty_extra);
    }

    std::vector<std::string> labels;
    for (const Candidate& c : candidates) labels.push_back(candidateLabel(c, files));
    const size_t chosen_index = chooseCandidate(labels, candidates, set_name, options);
    const bool chosen_by_user = options.series.has_value() || !options.series_uid.empty();
    const Candidate& chosen = candidates[chosen_index];
    const DicomFile& first = files[chosen.files.front()];

    Volume volume;
    std::vector<std::string> notes;
    if (chosen.multi_frame) {
        volume = !first.kretz.empty() ? readVolusonDicom(first, options, progress)
                                      : readEnhanced(first, source_of[chosen.files.front()]->load(), options, progress);
        notes.push_back(kind + ": read the " + (first.kretz.empty() ? "multi-frame file " : "Voluson 3D DICOM ") +
                        first.name);
    } else {
        checkSingleVolume(first.name, options);
        std::vector<SliceRef> slices;
        for (size_t i : chosen.files) slices.push_back({&files[i], 0, files[i].frame, files[i].name});
        volume = buildVolume(std::move(slices), set_name, options, progress, [&](const SliceRef& slice) {
            const size_t at = static_cast<size_t>(slice.file - files.data());
            return decodeDicomPixels(source_of[at]->load(), *slice.file);
        });
        notes.push_back("DICOM " + kind + ": " + seriesLabel(first, chosen.files.size()) + ", " + first.sop_class_name);
    }
    if (candidates.size() > 1) {
        std::string others = "other series in the " + kind + ", not read:";
        for (size_t s = 0; s < candidates.size(); ++s)
            if (s != chosen_index) others += (others.back() == ':' ? " " : "; ") + ("[" + std::to_string(s) + "] ") + labels[s];
        notes.push_back(others + (chosen_by_user ? " (series [" + std::to_string(chosen_index) + "] was chosen)"
                                                 : std::string(" (the series with the most slices is read)")));
        volume.series.options = labels;
        volume.series.chosen = static_cast<int64_t>(chosen_index);
    }
    if (non_dicom > 0 || !refused.empty())
        notes.push_back("skipped " + std::to_string(non_dicom) + " non-DICOM and " + std::to_string(refused.size()) +
                        " non-volume DICOM files");
    volume.notes.insert(volume.notes.begin(), notes.begin(), notes.end());
    return volume;
}

Volume readFolder(const std::filesystem::path& folder, const std::string& only_series, const ReadOptions& options,
                  const Progress& progress)
{
    const std::string name = folder.string();
    std::vector<std::filesystem::path> paths;
    bool has_subfolders = false;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
        std::error_code type_ec;
        if (entry.is_directory(type_ec)) has_subfolders = true;
        if (entry.is_regular_file(type_ec)) paths.push_back(entry.path());
    }
    if (ec) throw InputError(name, "", "the folder cannot be listed: " + ec.message());
    std::sort(paths.begin(), paths.end());

    std::vector<DicomSource> sources;
    int64_t non_dicom = 0;
    const uint64_t limit = maxDicomFileBytes(options);
    for (const std::filesystem::path& path : paths) {
        if (!hasMagic(path) && !endsWithNoCase(path.filename().string(), ".dcm")) {
            ++non_dicom;
            continue;
        }
        sources.push_back({path.string(), [path, limit] { return readDicomBytes(path, limit); }});
    }
    const char* extra = has_subfolders ? " (sub-folders are not searched: open the folder that holds the slices)" : "";
    return readSet(name, sources, non_dicom, only_series, "folder", extra, options, progress);
}

}  // namespace

bool isDicomFile(const std::filesystem::path& path)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return false;
    return endsWithNoCase(path.filename().string(), ".dcm") || hasMagic(path);
}

uint64_t maxDicomFileBytes(const ReadOptions& options)
{
    return static_cast<uint64_t>(std::max<int64_t>(options.max_voxels, 1)) * 8 + (uint64_t{64} << 20);
}

Volume readDicomSet(const std::string& set_name, const std::string& kind, const std::vector<DicomSource>& files,
                    int64_t non_dicom, const ReadOptions& options, const Progress& progress)
{
    progress.report("read", 0.0);
    return readSet(set_name, files, non_dicom, "", kind, "", options, progress);
}

Volume readDicom(const std::filesystem::path& path, const ReadOptions& options, const Progress& progress)
{
    progress.report("read", 0.0);
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) return readFolder(path, "", options, progress);
    const std::vector<uint8_t> bytes = readDicomBytes(path, maxDicomFileBytes(options));
    const DicomFile file = parseDicomFile(bytes, path.string());
    const bool series_chosen = options.series.has_value() || !options.series_uid.empty();
    if (!file.kretz.empty() || file.enhanced) {
        // A multi-frame file is one series: a choice must name it.
        const bool other = options.series_uid.empty() ? options.series.value_or(0) != 0 : options.series_uid != file.series_uid;
        if (other)
            throw InputError(path.string(), "series", "there is no series " +
                                                          (options.series_uid.empty() ? std::to_string(*options.series)
                                                                                      : quoteForMessage(options.series_uid)) +
                                                          ": this file holds one, [0] UID " + file.series_uid);
        if (!file.kretz.empty()) return readVolusonDicom(file, options, progress);
    }
    if (auto why = refusal(file)) throw *why;
    if (file.enhanced) return readEnhanced(file, bytes, options, progress);
    // One classic slice: read its series from its folder, as viewers do when one file of a series is opened (or,
    // with a series chosen, the folder's choice).
    if (file.series_uid.empty() || !file.frame.position)
        throw InputError(path.string(), "ImagePositionPatient (0020,0032)",
                         "a single 2D image without a position, not a 3D volume");
    const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    Volume volume = readFolder(folder, series_chosen ? "" : file.series_uid, options, progress);
    volume.notes.insert(volume.notes.begin(), path.filename().string() + " is one slice: read " +
                                                  (series_chosen ? "the chosen series" : "its series") + " from " +
                                                  folder.string());
    return volume;
}

}  // namespace fp
