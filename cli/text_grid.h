// Aligned text tables for the terminal that stay within a width: the CLI's
// metric tables and verification blocks (cli/metric_table_view.h).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace seaprop::cli {

// Rows of text cells, the same number in each row. The first
// `fixed_columns` columns (a row's name, its unit) are repeated at the left
// of every block; the others are the data columns (one per run).
struct TextGrid {
  std::size_t fixed_columns = 1;
  std::vector<std::vector<std::string>> rows;
};

// Columns two spaces apart, each as wide as its widest cell, no trailing
// blanks. Data columns that do not fit in `width` after the fixed ones go to
// the next block (a blank line between blocks); a block holds at least one,
// so only a single cell wider than `width` makes a line wider.
std::string render_grid(const TextGrid& grid, std::size_t width);

// Columns of `text` on a terminal: UTF-8 code points (every cell the CLI
// prints is one column per code point).
std::size_t display_width(const std::string& text);

// `text` broken at spaces into lines of at most `width` columns (a word
// longer than that stays whole), continuation lines indented by `indent`;
// every line ends with '\n'.
std::string wrap_text(const std::string& text, std::size_t width, std::size_t indent);

}  // namespace seaprop::cli
