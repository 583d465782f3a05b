#pragma once
// The one exception hierarchy of the core library: every error raised at a boundary (a file, user input)
// carries the file, the field and the reason, so a front end can print one clear line.
#include <stdexcept>
#include <string>

namespace fp {

/// An input or output problem the user can act on. what() is the one-line message "file: field: reason".
class Error : public std::runtime_error {
public:
    /// file: the path involved (may be empty); field: the header field or stage (may be empty); reason: what was wrong.
    Error(std::string file, std::string field, std::string reason);

    const std::string& file() const { return m_file; }
    const std::string& field() const { return m_field; }
    const std::string& reason() const { return m_reason; }

private:
    std::string m_file;
    std::string m_field;
    std::string m_reason;
};

/// A problem reading an input volume (bad header, missing or short data, unsupported content).
class InputError : public Error {
public:
    using Error::Error;
};

/// A problem writing the output (folder missing, not writable, disk full, rename failed).
class OutputError : public Error {
public:
    using Error::Error;
};

/// The mesh failed the print-readiness check; the pipeline refuses to write it.
class MeshCheckError : public Error {
public:
    using Error::Error;
};

/// The user cancelled; thrown from Progress::report() so every stage stops at its next report.
class CancelledError : public std::runtime_error {
public:
    CancelledError() : std::runtime_error("cancelled") {}
};

}  // namespace fp
