// `text` as one gzip member, in memory (tests and fuzz targets of the
// .stl.gz reader). Empty when zlib fails: a gzip member is never empty.
#pragma once

#include <zlib.h>

#include <string>
#include <string_view>

namespace seaprop::testing {

inline std::string gzip_text(std::string_view text, int level = Z_DEFAULT_COMPRESSION) {
  z_stream z{};
  if (deflateInit2(&z, level, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK) return "";
  std::string out(deflateBound(&z, text.size()) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const bool finished = deflate(&z, Z_FINISH) == Z_STREAM_END;
  out.resize(z.total_out);
  deflateEnd(&z);
  return finished ? out : "";
}

}  // namespace seaprop::testing
