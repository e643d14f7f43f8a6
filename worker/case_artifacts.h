// Makes the artifacts a case refers to available on this worker's disk.
//
// A stored case names its hull STL by sha256 (motions.geometry.stl.
// artifact_sha256); the engine reads files. localise_case_artifacts fetches
// each such artifact once into the worker's cache directory (file name = the
// sha256, content checked against it, written to a temporary file and
// renamed so that concurrent jobs never see half a file) and returns the
// case with the artifact replaced by the cached file's path.
#pragma once

#include <functional>
#include <string>

#include "engine/common/status.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop::worker {

// Returns the artifact's bytes (GetArtifact on the server).
using ArtifactFetcher = std::function<Result<std::string>(const std::string& sha256)>;

Result<v1::CaseSpec> localise_case_artifacts(v1::CaseSpec spec, const std::string& cache_directory,
                                             const ArtifactFetcher& fetch);

// Lower-case hex SHA-256 of `data`.
std::string sha256_hex(const std::string& data);

}  // namespace seaprop::worker
