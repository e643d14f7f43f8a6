// Random identifiers and secrets: `bytes` bytes from OpenSSL's CSPRNG
// (RAND_bytes), as lowercase hex (2 × bytes characters). Tokens, web
// sessions and lease ids are all made here.
#pragma once

#include <cstddef>
#include <string>

#include "engine/common/status.h"

namespace seaprop::server {

// Fails (internal) only when the OS entropy source is broken.
Result<std::string> random_hex(std::size_t bytes);

}  // namespace seaprop::server
