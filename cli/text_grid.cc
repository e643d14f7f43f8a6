#include "cli/text_grid.h"

#include <algorithm>

namespace seaprop::cli {
namespace {

std::vector<std::size_t> column_widths(const TextGrid& grid) {
  std::vector<std::size_t> widths;
  for (const auto& row : grid.rows) {
    widths.resize(std::max(widths.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], display_width(row[c]));
  }
  return widths;
}

// The rows of the fixed columns and data columns [first, last).
void render_block(const TextGrid& grid, const std::vector<std::size_t>& widths, std::size_t first, std::size_t last,
                  std::string& out) {
  for (const auto& row : grid.rows) {
    std::string line;
    auto put = [&](std::size_t c) {
      const std::string cell = c < row.size() ? row[c] : std::string();
      line += cell + std::string(widths[c] - display_width(cell) + 2, ' ');
    };
    for (std::size_t c = 0; c < grid.fixed_columns && c < widths.size(); ++c) put(c);
    for (std::size_t c = first; c < last; ++c) put(c);
    line.erase(line.find_last_not_of(' ') + 1);
    out += line + "\n";
  }
}

}  // namespace

std::size_t display_width(const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char ch) { return (static_cast<unsigned char>(ch) & 0xC0) != 0x80; }));
}

std::string render_grid(const TextGrid& grid, std::size_t width) {
  const auto widths = column_widths(grid);
  std::size_t fixed = 0;
  for (std::size_t c = 0; c < grid.fixed_columns && c < widths.size(); ++c) fixed += widths[c] + 2;
  std::string out;
  if (widths.size() <= grid.fixed_columns) {
    render_block(grid, widths, 0, 0, out);
    return out;
  }
  for (std::size_t first = grid.fixed_columns, last = first; first < widths.size(); first = last) {
    std::size_t used = fixed;
    while (last < widths.size() && (last == first || used + widths[last] <= width)) used += widths[last++] + 2;
    if (!out.empty()) out += "\n";
    render_block(grid, widths, first, last, out);
  }
  return out;
}

std::string wrap_text(const std::string& text, std::size_t width, std::size_t indent) {
  std::string out, line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    start = end + 1;
    if (word.empty()) continue;
    if (!line.empty() && display_width(line) + 1 + display_width(word) > width) {
      out += line + "\n";
      line = std::string(indent, ' ');
    }
    line += (line.empty() || line.find_first_not_of(' ') == std::string::npos ? "" : " ") + word;
  }
  if (!line.empty()) out += line + "\n";
  return out;
}

}  // namespace seaprop::cli
