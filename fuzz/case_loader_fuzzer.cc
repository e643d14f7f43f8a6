// Fuzzes the case loader (engine/case/case_loader.h): YAML or JSON text of
// any bytes, as `seaprop case create` reads a file and the CLI sends it.
//
// Beyond "no crash, no hang, bounded memory" it checks the loader's two
// promises on every text that loads: validate_case() runs on the result
// (the server's next step), and the canonical YAML and JSON of the loaded
// case load back to an equal message (case_loader.h: case_to_yaml).
#include <google/protobuf/util/message_differencer.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "engine/case/case_loader.h"
#include "engine/case/case_validation.h"

namespace {

using google::protobuf::util::MessageDifferencer;

// A broken round trip is a bug of the loader or the writer: abort, so that
// libFuzzer keeps the input as a crash.
void check_round_trip(const seaprop::v1::CaseSpec& spec, const std::string& text, const char* form) {
  seaprop::v1::CaseSpec again;
  const seaprop::Status s = seaprop::load_case_text(text, &again, nullptr);
  if (!s.is_ok()) {
    std::fprintf(stderr, "case_loader_fuzzer: canonical %s does not load: %s\n%s\n", form, s.message().c_str(),
                 text.c_str());
    std::abort();
  }
  if (!MessageDifferencer::Equals(spec, again)) {
    std::fprintf(stderr, "case_loader_fuzzer: canonical %s loads to another case:\n%s\n", form, text.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  seaprop::v1::CaseSpec spec;
  std::vector<seaprop::FieldError> errors;
  if (!seaprop::load_case_text(text, &spec, &errors).is_ok()) return 0;
  (void)seaprop::validate_case(spec);
  check_round_trip(spec, seaprop::case_to_yaml(spec), "YAML");
  check_round_trip(spec, seaprop::case_to_json(spec), "JSON");
  return 0;
}
