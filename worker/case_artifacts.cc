#include "worker/case_artifacts.h"

#include <openssl/evp.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/common/file_reader.h"

namespace seaprop::worker {
namespace {

// The cached copy of `sha256`, fetched when absent or not matching its name.
Result<std::filesystem::path> cached_artifact(const std::string& sha256, const std::filesystem::path& directory,
                                              const ArtifactFetcher& fetch) {
  const std::filesystem::path target = directory / sha256;
  if (auto existing = read_file(target.string()); existing.is_ok() && sha256_hex(*existing) == sha256) return target;
  auto content = fetch(sha256);
  if (!content.is_ok()) return content.status();
  if (sha256_hex(*content) != sha256) {
    return Status::data_loss("artifact " + sha256 + ": the server sent content with another sha256");
  }
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return Status::internal("cache directory " + directory.string() + ": " + error.message());
  const std::filesystem::path partial = directory / (sha256 + ".part" + std::to_string(::getpid()));
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out.write(content->data(), static_cast<std::streamsize>(content->size()));
    if (!out) return Status::internal("cannot write " + partial.string());
  }
  std::filesystem::rename(partial, target, error);
  if (error) return Status::internal("cannot rename " + partial.string() + ": " + error.message());
  return target;
}

}  // namespace

std::string sha256_hex(const std::string& data) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(data.data(), data.size(), digest, &length, EVP_sha256(), nullptr);
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) {
    hex += kHex[digest[i] >> 4];
    hex += kHex[digest[i] & 15];
  }
  return hex;
}

Result<v1::CaseSpec> localise_case_artifacts(v1::CaseSpec spec, const std::string& cache_directory,
                                             const ArtifactFetcher& fetch) {
  if (!spec.motions().geometry().has_stl()) return spec;
  v1::StlHull* stl = spec.mutable_motions()->mutable_geometry()->mutable_stl();
  if (stl->file_case() != v1::StlHull::kArtifactSha256) return spec;
  auto path = cached_artifact(stl->artifact_sha256(), cache_directory, fetch);
  if (!path.is_ok()) {
    const std::string message = "motions.geometry.stl.artifact_sha256: " + path.status().message();
    switch (path.status().code()) {
      case StatusCode::kDataLoss: return Status::data_loss(message);
      case StatusCode::kNotFound: return Status::not_found(message);
      default: return Status::internal(message);
    }
  }
  stl->set_path(std::filesystem::absolute(*path).string());
  return spec;
}

}  // namespace seaprop::worker
