#include "identify/log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <system_error>

#include "description/input_file.hpp"
#include "error.hpp"

namespace eomgen::identify {

namespace {

/// The four quantities of a log, in the order of their columns' prefixes.
constexpr const char* quantity_prefix[4] = {"q", "qd", "qdd", "tau"};

/// A cell of a row: its text without the spaces around it, and its 1-based column in the line.
struct Cell {
  std::string text;
  int column = 1;
};

bool is_space(char ch) { return ch == ' ' || ch == '\t'; }

/// The comma-separated cells of `line`, each trimmed; an empty cell's column is where it starts.
std::vector<Cell> split_cells(const std::string& line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  while (true) {
    std::size_t end = line.find(',', start);
    if (end == std::string::npos) end = line.size();
    std::size_t first = start, last = end;
    while (first < last && is_space(line[first])) ++first;
    while (last > first && is_space(line[last - 1])) --last;
    cells.push_back({line.substr(first, last - first), static_cast<int>(first == last ? start : first) + 1});
    if (end == line.size()) break;
    start = end + 1;
  }
  return cells;
}

/// `text` quoted for a message, shortened past 40 bytes.
std::string quote(const std::string& text) {
  return "'" + (text.size() > 40 ? text.substr(0, 37) + "..." : text) + "'";
}

/// The number in `text`, or the message that says why it is not one.
bool parse_number(const std::string& text, double& value, std::string& problem) {
  if (text.empty()) {
    problem = "expected a number, found an empty cell";
    return false;
  }
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+') ++first;  // from_chars takes no explicit plus sign
  const auto [end, ec] = std::from_chars(first, last, value);
  if (end != last || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    problem = "expected a number, found " + quote(text);
    return false;
  }
  if (ec == std::errc::result_out_of_range) {
    // Underflow is a number (0 or a subnormal); overflow is not finite.
    errno = 0;
    value = std::strtod(text.c_str(), nullptr);
    if (std::isinf(value)) {
      problem = "expected a finite number, found " + quote(text) + " (beyond the range of a double)";
      return false;
    }
  }
  if (!std::isfinite(value)) {
    problem = "expected a finite number, found " + quote(text);
    return false;
  }
  if (std::abs(value) > max_log_magnitude) {
    problem = fmt::format("expected a magnitude of at most {:g} (the fit's products would overflow), found {}", max_log_magnitude,
                          quote(text));
    return false;
  }
  return true;
}

/// Where a column of the header goes: quantity (0 q, 1 qd, 2 qdd, 3 tau) and entry.
struct Target {
  int quantity = 0;
  int entry = 0;
};

}  // namespace

LogColumns log_columns(const model::Model& model) {
  LogColumns columns;
  const int base_q = model.floating_base ? 7 : 0, base_v = model.floating_base ? 6 : 0;
  columns.q_names.assign(static_cast<std::size_t>(base_q), "");
  columns.v_names.assign(static_cast<std::size_t>(base_v), "");
  for (const model::Joint& joint : model.joints) {
    if (joint.mimic) continue;  // a coupled joint's coordinate is its source's: no column of its own
    columns.q_names.push_back(joint.name.raw());
    columns.v_names.push_back(joint.name.raw());
  }
  return columns;
}

Log parse_log(const std::string& text, const std::string& file, const LogColumns& columns) {
  const auto fail = [&](int line, int column, const std::string& field, const std::string& message) {
    throw DescriptionError(model::Location{file, line, column}, field, message);
  };

  // The lines, each without its line end (LF or CRLF); a UTF-8 byte order mark is not a character.
  std::vector<std::string> lines;
  {
    std::size_t start = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(std::move(line));
      start = end + 1;
    }
  }
  const auto blank = [](const std::string& line) {
    for (const char ch : line)
      if (!is_space(ch)) return false;
    return true;
  };

  // The header: the first line that is not blank.
  std::size_t header_index = 0;
  while (header_index < lines.size() && blank(lines[header_index])) ++header_index;
  if (header_index == lines.size())
    fail(1, 1, "", "expected a header row (q1, ..., qd1, ..., qdd1, ..., tau1, ...), found an empty file");
  const int header_line = static_cast<int>(header_index) + 1;

  const std::size_t nq = columns.q_names.size(), nv = columns.v_names.size();
  std::map<std::string, Target> accepted;  // column name -> where it goes
  const auto entry_names = [&](int quantity) -> const std::vector<std::string>& {
    return quantity == 0 ? columns.q_names : columns.v_names;
  };
  for (int quantity = 0; quantity < 4; ++quantity) {
    const std::vector<std::string>& names = entry_names(quantity);
    for (std::size_t k = 0; k < names.size(); ++k) {
      accepted[quantity_prefix[quantity] + std::to_string(k + 1)] = {quantity, static_cast<int>(k)};
      if (!names[k].empty()) accepted[std::string(quantity_prefix[quantity]) + "_" + names[k]] = {quantity, static_cast<int>(k)};
    }
  }

  const std::vector<Cell> header = split_cells(lines[header_index]);
  std::map<std::string, int> seen;                // column name -> its column in the header line
  std::vector<int> source[4];                     // quantity, entry -> the cell index it is read from
  for (int quantity = 0; quantity < 4; ++quantity) source[quantity].assign(quantity == 0 ? nq : nv, -1);
  for (std::size_t c = 0; c < header.size(); ++c) {
    const Cell& cell = header[c];
    if (cell.text.empty()) fail(header_line, cell.column, "header", "expected a column name, found an empty cell");
    const auto [it, fresh] = seen.emplace(cell.text, cell.column);
    if (!fresh)
      fail(header_line, cell.column, cell.text,
           "expected each column once, found it again (first at column " + std::to_string(it->second) + ")");
    const auto target = accepted.find(cell.text);
    if (target == accepted.end()) continue;
    int& from = source[target->second.quantity][static_cast<std::size_t>(target->second.entry)];
    if (from >= 0)
      fail(header_line, cell.column, cell.text,
           "expected each entry once, found it again (as " + header[static_cast<std::size_t>(from)].text + " at column " +
               std::to_string(header[static_cast<std::size_t>(from)].column) + ")");
    from = static_cast<int>(c);
  }
  // The time, and the rates a log may leave out (all of a quantity's columns, not some) where it
  // has the time to estimate them from.
  int t_source = -1;
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c].text == "t") t_source = static_cast<int>(c);
  bool present[4] = {true, true, true, true};
  for (int quantity = 1; quantity <= 2; ++quantity) {
    const std::vector<int>& from = source[quantity];
    present[quantity] = from.empty() || std::any_of(from.begin(), from.end(), [](int c) { return c >= 0; });
  }
  if (!present[1] && present[2])
    fail(header_line, 1, "header", "expected qd1.. columns beside the qdd1.. columns (or neither, estimated from q and t), found none");
  std::string missing;
  for (int quantity = 0; quantity < 4; ++quantity) {
    if (!present[quantity] && t_source >= 0) continue;
    const std::vector<std::string>& names = entry_names(quantity);
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (source[quantity][k] >= 0) continue;
      missing += (missing.empty() ? "" : ", ") + (quantity_prefix[quantity] + std::to_string(k + 1));
      if (!names[k].empty()) missing += " (or " + std::string(quantity_prefix[quantity]) + "_" + names[k] + ")";
    }
  }
  if (!missing.empty())
    fail(header_line, 1, "header",
         "expected the columns " + missing + ", found none of that name" +
             (t_source < 0 && (!present[1] || !present[2]) ? " (without qd or qdd columns, a t column to estimate them from q)" : ""));

  // The samples.
  std::vector<std::vector<double>> values(4);
  std::vector<double> times;
  Log log;
  log.file = file;
  log.header_line = header_line;
  log.has_qd = present[1];
  log.has_qdd = present[2];
  for (std::size_t i = header_index + 1; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (blank(line)) continue;
    const int line_number = static_cast<int>(i) + 1;
    const std::vector<Cell> cells = split_cells(line);
    if (cells.size() != header.size()) {
      const int column = cells.size() < header.size() ? static_cast<int>(line.size()) + 1 : cells[header.size()].column;
      fail(line_number, column, "", "expected " + std::to_string(header.size()) + " cells as in the header, found " +
                                        std::to_string(cells.size()));
    }
    if (t_source >= 0) {
      const Cell& cell = cells[static_cast<std::size_t>(t_source)];
      double value = 0;
      std::string problem;
      if (!parse_number(cell.text, value, problem)) fail(line_number, cell.column, "t", problem);
      times.push_back(value);
      log.t_columns.push_back(cell.column);
    }
    for (int quantity = 0; quantity < 4; ++quantity) {
      if (!present[quantity]) continue;
      for (const int c : source[quantity]) {
        const Cell& cell = cells[static_cast<std::size_t>(c)];
        double value = 0;
        std::string problem;
        if (!parse_number(cell.text, value, problem)) fail(line_number, cell.column, header[static_cast<std::size_t>(c)].text, problem);
        values[static_cast<std::size_t>(quantity)].push_back(value);
      }
    }
    log.lines.push_back(line_number);
  }
  log.end_line = static_cast<int>(lines.size()) + 1;
  if (log.lines.empty()) fail(log.end_line, 1, "", "expected samples after the header, found none");

  const auto rows = static_cast<Eigen::Index>(log.lines.size());
  const auto matrix = [&](int quantity, std::size_t cols) {
    // values are row after row: row-major.
    Eigen::MatrixXd m(rows, static_cast<Eigen::Index>(cols));
    const std::vector<double>& v = values[static_cast<std::size_t>(quantity)];
    for (Eigen::Index r = 0; r < rows; ++r)
      for (Eigen::Index k = 0; k < m.cols(); ++k) m(r, k) = v[static_cast<std::size_t>(r * m.cols() + k)];
    return m;
  };
  log.q = matrix(0, nq);
  if (present[1]) log.qd = matrix(1, nv);
  if (present[2]) log.qdd = matrix(2, nv);
  log.tau = matrix(3, nv);
  if (t_source >= 0) log.t = Eigen::Map<const Eigen::VectorXd>(times.data(), static_cast<Eigen::Index>(times.size()));
  return log;
}

Log read_log(const std::string& path, const LogColumns& columns) {
  // A log is read once: a pipe (a FIFO, /dev/stdin) is as good as a file.
  std::string text;
  if (const auto problem = description::read_input_file(path, true, text)) throw IoError(path, "cannot read: " + problem->why);
  return parse_log(text, path, columns);
}

}  // namespace eomgen::identify
