#include "core/io/header_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/io/data_file.h"
#include "core/error.h"
#include "core/huge_page_allocator.h"

namespace fp {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

char lowerAscii(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

const char* axisName(size_t axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

}  // namespace

std::string_view trimSpace(std::string_view text)
{
    while (!text.empty() && isSpace(text.front())) text.remove_prefix(1);
    while (!text.empty() && isSpace(text.back())) text.remove_suffix(1);
    return text;
}

std::string toLowerAscii(std::string_view text)
{
    std::string lower(text);
    for (char& c : lower) c = lowerAscii(c);
    return lower;
}

bool endsWithNoCase(std::string_view text, std::string_view suffix)
{
    if (suffix.size() > text.size()) return false;
    return toLowerAscii(text.substr(text.size() - suffix.size())) == toLowerAscii(suffix);
}

std::vector<std::string_view> splitWords(std::string_view text)
{
    std::vector<std::string_view> words;
    size_t pos = 0;
    while (pos < text.size()) {
        while (pos < text.size() && isSpace(text[pos])) ++pos;
        const size_t start = pos;
        while (pos < text.size() && !isSpace(text[pos])) ++pos;
        if (pos > start) words.push_back(text.substr(start, pos - start));
    }
    return words;
}

std::optional<std::pair<std::string_view, std::string_view>> splitKeyValue(std::string_view line, std::string_view separator)
{
    const size_t at = line.find(separator);
    if (at == std::string_view::npos) return std::nullopt;
    return std::pair{trimSpace(line.substr(0, at)), trimSpace(line.substr(at + separator.size()))};
}

std::string quoteForMessage(std::string_view text)
{
    constexpr size_t kMaxShown = 60;
    std::string quoted = "\"";
    for (size_t i = 0; i < text.size() && i < kMaxShown; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7f) {
            quoted += static_cast<char>(c);
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", c);
            quoted += hex;
        }
    }
    if (text.size() > kMaxShown) quoted += "...";
    return quoted + "\"";
}

int64_t parseInteger(std::string_view word, const std::string& file, const std::string& field)
{
    std::string_view digits = word;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    int64_t value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || ec != std::errc{} || end != digits.data() + digits.size())
        throw InputError(file, field, "expected an integer, got " + quoteForMessage(word));
    return value;
}

double parseFinite(std::string_view word, const std::string& file, const std::string& field)
{
    std::string_view digits = word;
    if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || ec != std::errc{} || end != digits.data() + digits.size() || !std::isfinite(value))
        throw InputError(file, field, "expected a finite number, got " + quoteForMessage(word));
    return value;
}

std::vector<int64_t> parseIntegers(std::string_view text, size_t count, const std::string& file, const std::string& field)
{
    const auto words = splitWords(text);
    if (words.size() != count)
        throw InputError(file, field,
                         "expected " + std::to_string(count) + " integers, got " + quoteForMessage(trimSpace(text)));
    std::vector<int64_t> values;
    for (const auto word : words) values.push_back(parseInteger(word, file, field));
    return values;
}

std::vector<double> parseFinites(std::string_view text, size_t count, const std::string& file, const std::string& field)
{
    const auto words = splitWords(text);
    if (words.size() != count)
        throw InputError(file, field,
                         "expected " + std::to_string(count) + " numbers, got " + quoteForMessage(trimSpace(text)));
    std::vector<double> values;
    for (const auto word : words) values.push_back(parseFinite(word, file, field));
    return values;
}

bool parseBoolean(std::string_view word, const std::string& file, const std::string& field)
{
    const std::string lower = toLowerAscii(trimSpace(word));
    if (lower == "true" || lower == "1" || lower == "yes") return true;
    if (lower == "false" || lower == "0" || lower == "no") return false;
    throw InputError(file, field, "expected True or False, got " + quoteForMessage(word));
}

std::string readHeaderText(const std::filesystem::path& path)
{
    const uint64_t size = regularFileSize(path, "");
    std::ifstream in = openRegularFile(path, "");
    std::string text;
    assignResident(text, static_cast<size_t>(std::min<uint64_t>(size, kMaxHeaderBytes)), '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<size_t>(in.gcount()));
    return text;
}

int64_t checkedVoxelCount(const std::array<int64_t, 3>& dims, int64_t max_voxels, const std::string& file,
                          const std::string& field)
{
    int64_t count = 1;
    for (size_t axis = 0; axis < 3; ++axis) {
        if (dims[axis] < 1)
            throw InputError(file, field,
                             std::string("the ") + axisName(axis) + " size must be at least 1, got " +
                                 std::to_string(dims[axis]));
        if (__builtin_mul_overflow(count, dims[axis], &count) || count > max_voxels)
            throw InputError(file, field,
                             std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                                 std::to_string(dims[2]) + " voxels is more than the limit of " +
                                 std::to_string(max_voxels));
    }
    return count;
}

size_t checkedByteCount(int64_t voxels, size_t sample_size, const std::string& file, const std::string& field)
{
    size_t bytes = 0;
    if (voxels < 0 || __builtin_mul_overflow(static_cast<uint64_t>(voxels), sample_size, &bytes) ||
        bytes > static_cast<size_t>(PTRDIFF_MAX))
        throw InputError(file, field, std::to_string(voxels) + " samples of " + std::to_string(sample_size) +
                                          " bytes do not fit in memory");
    return bytes;
}

void checkSpacing(const std::array<double, 3>& spacing, const std::string& file, const std::string& field)
{
    for (size_t axis = 0; axis < 3; ++axis) {
        if (!std::isfinite(spacing[axis]))
            throw InputError(file, field, std::string("the ") + axisName(axis) + " spacing is not a finite number");
        if (spacing[axis] == 0.0)
            throw InputError(file, field, std::string("the ") + axisName(axis) + " spacing is zero");
    }
}

void normalizeAxes(const std::string& file, const std::string& field, std::array<double, 3>& spacing,
                   std::array<double, 9>& direction)
{
    for (size_t axis = 0; axis < 3; ++axis) {
        double step[3];
        for (size_t row = 0; row < 3; ++row) step[row] = direction[row * 3 + axis] * spacing[axis];
        const double length = std::hypot(step[0], step[1], step[2]);
        if (!std::isfinite(length) || length == 0.0)
            throw InputError(file, field,
                             std::string("the ") + axisName(axis) + " axis direction is zero or not finite");
        for (size_t row = 0; row < 3; ++row) direction[row * 3 + axis] = step[row] / length;
        spacing[axis] = length;
    }
    const auto& d = direction;
    const double det = d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) +
                       d[2] * (d[3] * d[7] - d[4] * d[6]);
    // Unit columns: |det| is 1 for orthogonal axes and 0 for parallel ones.
    if (!(std::abs(det) > 1e-6)) throw InputError(file, field, "the axis directions are parallel (degenerate)");
}

}  // namespace fp
