// Fuzzes the `--set` overrides (engine/case/case_overrides.h) as the server
// applies them at SubmitRun: each line of the input is one override, applied
// in order to the DTC calm-water example, then the result is validated.
// The server bounds a submission to limits.overrides (64) overrides of at
// most 1024 characters (server/service/run_submission.cc); longer lines and
// further lines are cut to those bounds here, so only what the server lets
// through is fuzzed.
//
// Checks beyond "no crash": a refused override leaves the case unchanged
// (apply_override's contract), and the resolved case still serializes to a
// message that parses back (what the server stores).
#include <google/protobuf/util/message_differencer.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "engine/case/case_loader.h"
#include "engine/case/case_overrides.h"
#include "engine/case/case_validation.h"

namespace {

constexpr size_t kMaxOverrides = 64;        // server Limits::overrides
constexpr size_t kMaxOverrideChars = 1024;  // check_run_options

seaprop::v1::CaseSpec* base_case = nullptr;

void fail(const char* what, std::string_view line) {
  std::fprintf(stderr, "case_overrides_fuzzer: %s: '%.*s'\n", what, static_cast<int>(line.size()), line.data());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  base_case = new seaprop::v1::CaseSpec;
  const seaprop::Status s = seaprop::load_case_file(SEAPROP_SOURCE_DIR "/examples/dtc_calm.yaml", base_case, nullptr);
  if (!s.is_ok()) {
    std::fprintf(stderr, "case_overrides_fuzzer: examples/dtc_calm.yaml: %s\n", s.message().c_str());
    std::abort();
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  seaprop::v1::CaseSpec spec = *base_case;
  for (size_t applied = 0; applied < kMaxOverrides && !input.empty(); ++applied) {
    const size_t end = std::min(input.find('\n'), input.size());
    const std::string_view line = input.substr(0, std::min(end, kMaxOverrideChars));
    input.remove_prefix(std::min(end + 1, input.size()));
    const seaprop::v1::CaseSpec before = spec;
    if (!seaprop::apply_override(&spec, line).is_ok() &&
        !google::protobuf::util::MessageDifferencer::Equals(before, spec)) {
      fail("a refused override changed the case", line);
    }
  }
  (void)seaprop::validate_case(spec);
  seaprop::v1::CaseSpec stored;
  if (!stored.ParseFromString(spec.SerializeAsString())) fail("the resolved case does not parse back", "");
  return 0;
}
