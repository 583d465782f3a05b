#pragma once
// Helpers shared by the text-header readers (MetaImage "Key = Value", NRRD "field: value"): splitting lines,
// strict number parsing, and the checks every reader applies to the geometry a header claims.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fp {

/// Largest text header a reader accepts; a longer one (or one that never ends) is refused.
inline constexpr size_t kMaxHeaderBytes = size_t{1} << 20;

/// The text without leading and trailing spaces, tabs, CR and LF.
std::string_view trimSpace(std::string_view text);

/// An ASCII lower-case copy of the text.
std::string toLowerAscii(std::string_view text);

/// True when text ends with suffix, ignoring ASCII case.
bool endsWithNoCase(std::string_view text, std::string_view suffix);

/// The whitespace-separated words of the text.
std::vector<std::string_view> splitWords(std::string_view text);

/// Splits "key<separator>value" at the first separator; both parts trimmed. nullopt when there is no separator.
std::optional<std::pair<std::string_view, std::string_view>> splitKeyValue(std::string_view line, std::string_view separator);

/// The text in double quotes for an error message: at most 60 characters, non-printable bytes as \xNN.
std::string quoteForMessage(std::string_view text);

/// Parses a whole word as a base-10 integer (optional sign).
/// Throws InputError(file, field, ...) on an empty word, trailing garbage or overflow.
int64_t parseInteger(std::string_view word, const std::string& file, const std::string& field);

/// Parses a whole word as a finite number (from_chars syntax, optional leading '+').
/// Throws InputError(file, field, ...) on trailing garbage, NaN, inf or out-of-range values.
double parseFinite(std::string_view word, const std::string& file, const std::string& field);

/// Parses exactly `count` whitespace-separated integers.
/// Throws InputError(file, field, ...) on a different count or a malformed number.
std::vector<int64_t> parseIntegers(std::string_view text, size_t count, const std::string& file, const std::string& field);

/// Parses exactly `count` whitespace-separated finite numbers.
/// Throws InputError(file, field, ...) on a different count or a malformed or non-finite number.
std::vector<double> parseFinites(std::string_view text, size_t count, const std::string& file, const std::string& field);

/// Parses True/False, 1/0, yes/no (any case).
/// Throws InputError(file, field, ...) on anything else.
bool parseBoolean(std::string_view word, const std::string& file, const std::string& field);

/// Reads the start of a file as text: the whole file, or its first kMaxHeaderBytes bytes when longer.
/// Throws InputError(file, "", ...) if the file is missing, not a regular file, or unreadable.
std::string readHeaderText(const std::filesystem::path& path);

/// The product of the dims, overflow-safe.
/// Throws InputError(file, field, ...) if a dim is < 1 or the product exceeds max_voxels (nothing is allocated).
int64_t checkedVoxelCount(const std::array<int64_t, 3>& dims, int64_t max_voxels, const std::string& file,
                          const std::string& field);

/// The byte count of `voxels` samples of `sample_size` bytes, overflow-safe.
/// Throws InputError(file, field, ...) if it does not fit in memory's address range.
size_t checkedByteCount(int64_t voxels, size_t sample_size, const std::string& file, const std::string& field);

/// Checks spacing values are finite and non-zero (negative is allowed: normalizeAxes() turns it into a flip).
/// Throws InputError(file, field, ...) naming the axis otherwise.
void checkSpacing(const std::array<double, 3>& spacing, const std::string& file, const std::string& field);

/// Rewrites (spacing, direction) so each spacing is positive and each direction column has unit length, keeping
/// every axis step spacing[a] * column a unchanged: a negative spacing becomes positive with its column flipped.
/// Precondition: checkSpacing() passed. direction is row-major, column a = axis a (any length).
/// Throws InputError(file, field, ...) if a column is zero or not finite, or the axes are (nearly) parallel.
void normalizeAxes(const std::string& file, const std::string& field, std::array<double, 3>& spacing,
                   std::array<double, 9>& direction);

}  // namespace fp
