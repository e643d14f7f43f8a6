// Fuzzes the series.csv reader (engine/io/series_csv.h) that `seaprop
// analyze` runs on a file: any bytes as the text. A series that reads must
// be rectangular (values = rows × channels).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "engine/io/series_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const seaprop::Result<seaprop::Series> series = seaprop::read_series_csv(text);
  if (!series.is_ok()) return 0;
  if (series->values.size() != series->rows() * series->channels.size()) std::abort();
  return 0;
}
