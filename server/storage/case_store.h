// CaseStore: cases, their revisions and content-addressed artifacts.
// Free functions on a Connection (compose them inside one transaction).
#pragma once

#include <string>
#include <vector>

#include "server/storage/database.h"
#include "server/storage/records.h"

namespace seaprop::server {

// Creates case `name` with revision 1. ALREADY_EXISTS when the name is taken.
Result<CaseRecord> create_case(Connection& c, const std::string& name, const std::string& spec,
                               const std::string& spec_json, int64_t now);
// Adds the next revision of case_id. NOT_FOUND when absent.
Result<CaseRecord> add_revision(Connection& c, int64_t case_id, const std::string& spec,
                                const std::string& spec_json, int64_t now);
// revision 0 = latest. Either case_id > 0 or name non-empty.
Result<CaseRecord> load_case(Connection& c, int64_t case_id, const std::string& name, int64_t revision);
// Newest first; spec fields left empty.
Result<std::vector<CaseRecord>> list_cases(Connection& c, const std::string& name_prefix, int64_t before_id, int limit);

struct ArtifactRecord {
  std::string sha256;
  std::string media_type;
  std::string content;
};
// Stores content under its sha256; returns true when it already existed.
Result<bool> put_artifact(Connection& c, const std::string& sha256, const std::string& media_type,
                          const std::string& content, int64_t now);
Result<ArtifactRecord> load_artifact(Connection& c, const std::string& sha256);
// Whether an artifact is stored, without reading its content.
Result<bool> artifact_exists(Connection& c, const std::string& sha256);

}  // namespace seaprop::server
