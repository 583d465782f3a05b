#include "core/error.h"

namespace fp {
namespace {

std::string composeMessage(const std::string& file, const std::string& field, const std::string& reason)
{
    std::string message;
    if (!file.empty()) message += file + ": ";
    if (!field.empty()) message += field + ": ";
    return message + reason;
}

}  // namespace

Error::Error(std::string file, std::string field, std::string reason)
    : std::runtime_error(composeMessage(file, field, reason)),
      m_file(std::move(file)),
      m_field(std::move(field)),
      m_reason(std::move(reason))
{
}

}  // namespace fp
