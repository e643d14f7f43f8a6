#include "engine/common/file_reader.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace seaprop {

Result<std::string> read_file(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::not_found("cannot read " + path + " (" + std::strerror(errno) + ")");
  // Read one byte past the bound, so that an oversized file is reported as
  // such without reading all of it.
  std::string content;
  char buffer[1 << 16];
  while (content.size() <= max_bytes) {
    in.read(buffer, sizeof buffer);
    content.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (!in) break;
  }
  if (content.size() > max_bytes)
    return Status::resource_exhausted(path + " is larger than " + std::to_string(max_bytes) + " bytes");
  if (in.bad()) return Status::data_loss("reading " + path + " failed (" + std::strerror(errno) + ")");
  return content;
}

Result<std::string> read_setting_file(const std::string& setting, const std::string& path, std::size_t max_bytes) {
  Result<std::string> content = read_file(path, max_bytes);
  if (!content.is_ok()) return Status::invalid_argument(setting + ": " + content.status().message());
  if (content->empty()) return Status::invalid_argument(setting + ": " + path + " is empty");
  return content;
}

Result<std::string> read_first_line(const std::string& path) {
  ASSIGN_OR_RETURN(auto content, read_file(path, 1 << 20));
  std::string line = content.substr(0, content.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  return line;
}

}  // namespace seaprop
