#pragma once
// Compressing test payloads the way writers do, for hand-made compressed volume files.
#include <string>

namespace fp::test {

/// The bytes as a gzip stream (RFC 1952), as NRRD "encoding: gzip" and .nii.gz files hold them.
std::string gzipBytes(const std::string& data);

}  // namespace fp::test
