#include "core/io/dicom_file.h"

#include <fstream>
#include <mutex>
#include <new>

#include "core/error.h"
#include "core/io/data_file.h"
#include "core/io/dicom_toolkit.h"

#if defined(FETALPRINT_DICOM_MODULE)
#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#endif

namespace fp {

std::vector<uint8_t> readDicomBytes(const std::filesystem::path& path, uint64_t max_bytes)
{
    const uint64_t size = regularFileSize(path, "");
    if (size > max_bytes)
        throw InputError(path.string(), "", "the file has " + std::to_string(size) + " bytes, more than the limit of " +
                                                std::to_string(max_bytes));
    std::ifstream in = openRegularFile(path, "");
    std::vector<uint8_t> bytes(static_cast<size_t>(size));
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
    if (static_cast<uint64_t>(in.gcount()) != size) throw InputError(path.string(), "", "reading the file failed");
    return bytes;
}

#if defined(FETALPRINT_DICOM_MODULE)
namespace {

// The module's entry points, opened once, on first use; or why it could not be opened.
struct Toolkit {
    decltype(&fetalprint_dicom_parse) parse = nullptr;
    decltype(&fetalprint_dicom_decode) decode = nullptr;
    std::string failure;
};

constexpr const char* kModuleName = "libfetalprint_dicom.so";

// Where the module may be: installed beside the program's libraries (FETALPRINT_DICOM_MODULE_FROM_BIN, relative
// to the program's folder), else where this build put it.
std::vector<std::filesystem::path> moduleCandidates()
{
    std::vector<std::filesystem::path> candidates;
    char self[PATH_MAX];
    const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
    if (n > 0) {
        const std::filesystem::path program(std::string(self, static_cast<size_t>(n)));
        candidates.push_back(program.parent_path() / FETALPRINT_DICOM_MODULE_FROM_BIN / kModuleName);
    }
    candidates.emplace_back(FETALPRINT_DICOM_MODULE_BUILD_PATH);
    return candidates;
}

Toolkit openToolkit()
{
    Toolkit toolkit;
    std::string tried;
    for (const std::filesystem::path& path : moduleCandidates()) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) {
            tried += (tried.empty() ? "" : " or ") + path.string();
            continue;
        }
        void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // kept open for the process's life
        if (module == nullptr) {
            const char* why = ::dlerror();
            toolkit.failure = "DICOM support could not be loaded from " + path.string() + ": " + (why ? why : "unknown error");
            return toolkit;
        }
        const auto version = reinterpret_cast<decltype(&fetalprint_dicom_toolkit_version)>(
            ::dlsym(module, "fetalprint_dicom_toolkit_version"));
        toolkit.parse = reinterpret_cast<decltype(toolkit.parse)>(::dlsym(module, "fetalprint_dicom_parse"));
        toolkit.decode = reinterpret_cast<decltype(toolkit.decode)>(::dlsym(module, "fetalprint_dicom_decode"));
        if (version == nullptr || toolkit.parse == nullptr || toolkit.decode == nullptr || version() != kDicomToolkitVersion) {
            toolkit = {};
            toolkit.failure = "DICOM support in " + path.string() + " is from another version of FetalPrint; reinstall it";
        }
        return toolkit;
    }
    toolkit.failure = "DICOM support is not installed: no " + std::string(kModuleName) + " at " + tried;
    return toolkit;
}

const Toolkit& toolkit(const std::string& file)
{
    static std::once_flag once;
    static Toolkit opened;
    std::call_once(once, [] { opened = openToolkit(); });
    if (!opened.failure.empty()) throw InputError(file, "", opened.failure);
    return opened;
}

[[noreturn]] void rethrow(const DicomToolkitError& error)
{
    if (error.out_of_memory) throw std::bad_alloc();
    throw InputError(error.file, error.field, error.reason);
}

}  // namespace

DicomFile parseDicomFile(std::span<const uint8_t> bytes, const std::string& name)
{
    DicomFile file;
    DicomToolkitError error;
    if (!toolkit(name).parse(bytes.data(), bytes.size(), &name, &file, &error)) rethrow(error);
    return file;
}

DicomPixels decodeDicomPixels(std::span<const uint8_t> bytes, const DicomFile& file)
{
    DicomPixels pixels;
    DicomToolkitError error;
    if (!toolkit(file.name).decode(bytes.data(), bytes.size(), &file, &pixels, &error)) rethrow(error);
    return pixels;
}
#else
DicomFile parseDicomFile(std::span<const uint8_t> bytes, const std::string& name)
{
    return toolkitParseDicomFile(bytes, name);
}

DicomPixels decodeDicomPixels(std::span<const uint8_t> bytes, const DicomFile& file)
{
    return toolkitDecodeDicomPixels(bytes, file);
}
#endif

}  // namespace fp
