// Reading a whole file: the one helper every program of seaprop uses, so
// that an unreadable, oversized or truncated file is always an error that
// names the path and the reason (never an empty string taken for content).
#pragma once

#include <cstddef>
#include <string>

#include "engine/common/status.h"

namespace seaprop {

// Files larger than this are refused unless the caller passes its own bound.
inline constexpr std::size_t kDefaultMaxFileBytes = std::size_t{1} << 30;  // 1 GiB

// The file's bytes. NotFound when it cannot be opened (with the system's
// reason), ResourceExhausted when it holds more than max_bytes, DataLoss when
// reading fails part way.
Result<std::string> read_file(const std::string& path, std::size_t max_bytes = kDefaultMaxFileBytes);

// The file a setting names (a PEM file, say): read_file bounded to
// max_bytes, and empty counts as an error. Errors are InvalidArgument
// prefixed with `setting` ("tls.cert: cannot read /etc/... (No such file or
// directory)"), so that a mistyped path is reported where it was set.
Result<std::string> read_setting_file(const std::string& setting, const std::string& path,
                                      std::size_t max_bytes = std::size_t{1} << 20);

// The first line, without trailing CR or spaces (a token file's form).
Result<std::string> read_first_line(const std::string& path);

}  // namespace seaprop
