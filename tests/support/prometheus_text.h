// Reading the Prometheus text exposition format in tests: each sample line
// `name{label="value",...} number` as a name, its labels and its value
// (HELP/TYPE comments skipped), and a lookup by name and some labels.
// Enough of the format for what prometheus-cpp writes (no escapes in our
// label values, no timestamps).
#pragma once

#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace seaprop::testing {

struct PromSample {
  std::string name;
  std::map<std::string, std::string> labels;
  double value = 0;
};

inline std::vector<PromSample> parse_prometheus_text(const std::string& text) {
  std::vector<PromSample> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    PromSample s;
    std::size_t i = line.find_first_of("{ ");
    if (i == std::string::npos) continue;
    s.name = line.substr(0, i);
    if (line[i] == '{') {
      const std::size_t close = line.find('}', i);
      if (close == std::string::npos) continue;
      std::size_t at = i + 1;
      while (at < close) {
        const std::size_t eq = line.find("=\"", at);
        const std::size_t quote = line.find('"', eq + 2);
        if (eq == std::string::npos || quote == std::string::npos || quote > close) break;
        s.labels[line.substr(at, eq - at)] = line.substr(eq + 2, quote - eq - 2);
        at = quote + 1;
        if (at < close && line[at] == ',') ++at;
      }
      i = close + 1;
    }
    try {
      s.value = std::stod(line.substr(i));
    } catch (...) {
      continue;
    }
    out.push_back(std::move(s));
  }
  return out;
}

// The value of the one sample named `name` whose labels include `labels`;
// nullopt when there is none (or more than one).
inline std::optional<double> prom_value(const std::vector<PromSample>& samples, const std::string& name,
                                        const std::map<std::string, std::string>& labels = {}) {
  std::optional<double> found;
  for (const PromSample& s : samples) {
    if (s.name != name) continue;
    bool match = true;
    for (const auto& [k, v] : labels) {
      auto it = s.labels.find(k);
      if (it == s.labels.end() || it->second != v) match = false;
    }
    if (!match) continue;
    if (found) return std::nullopt;
    found = s.value;
  }
  return found;
}

inline std::optional<double> prom_value(const std::string& text, const std::string& name,
                                        const std::map<std::string, std::string>& labels = {}) {
  return prom_value(parse_prometheus_text(text), name, labels);
}

}  // namespace seaprop::testing
