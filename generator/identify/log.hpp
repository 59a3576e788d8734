// The logs that identification reads: a CSV file of states and joint torques, one sample a row.
//
// A header row names the columns: `q1 .. q<nq>`, `qd1 .. qd<nv>`, `qdd1 .. qdd<nv>`,
// `tau1 .. tau<nv>` (1-based), or by joint name `q_<joint>`, `qd_<joint>`, `qdd_<joint>`,
// `tau_<joint>`, and the time `t` in seconds; any other column (a current, ...) is ignored. Cells are separated by commas
// with optional spaces around them; CRLF line ends, a UTF-8 byte order mark, blank lines and a
// missing final newline are accepted. Everything else is refused with its place in the file
// (a DescriptionError "data.csv:7:12: qd2: expected a number, found 'abc'").
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "description/checks.hpp"
#include "model/model.hpp"

namespace eomgen::identify {

/// The columns a log must have. Entry k of q is the column `q<k+1>`, or `q_<q_names[k]>` where
/// that name is not empty; the same for qd, qdd and tau over v_names.
struct LogColumns {
  std::vector<std::string> q_names;  // nq entries: the joint's name, "" for a floating base's pose
  std::vector<std::string> v_names;  // nv entries: the joint's name, "" for a floating base's twist
};

/// The columns of a model's log: its joints by index or by name. A floating base's position and
/// quaternion (the first 7 entries of q) and its twist (the first 6 of v) are by index only.
LogColumns log_columns(const model::Model& model);

/// A log: the samples in file order. A log may lack the qd columns and the qdd columns (each
/// all or none) where it has a `t` column: estimate_rates() (rates.hpp) estimates them.
struct Log {
  std::string file;
  Eigen::MatrixXd q, qd, qdd, tau;  // a row per sample: nq, nv, nv and nv columns (qd, qdd empty where missing)
  Eigen::VectorXd t;                // the times, where the log has a t column; empty otherwise
  bool has_qd = true, has_qdd = true;
  std::vector<int> lines;           // the line of the file each sample is on
  std::vector<int> t_columns;       // the column of each sample's t cell (where there is one)
  int header_line = 1;
  int end_line = 1;                 // the line after the last one (where a missing sample would be)
  int samples() const { return static_cast<int>(q.rows()); }
  int nv() const { return static_cast<int>(tau.cols()); }
};

/// The largest magnitude a number of a log may have: the description's bound
/// (description::max_magnitude), so that the regressor's products of the log's numbers and the
/// description's (m L^2 qd^2) and the fit's squares of them stay far from overflow.
constexpr double max_log_magnitude = description::max_magnitude;

/// The log in `text` (named `file` in messages). Throws a DescriptionError at the first problem:
/// a missing or duplicate column, an empty cell, a non-number, NaN or infinity, a number beyond
/// max_log_magnitude, a row with more or fewer cells than the header, no samples.
Log parse_log(const std::string& text, const std::string& file, const LogColumns& columns);

/// parse_log() of the file at `path`; an IoError if it cannot be read.
Log read_log(const std::string& path, const LogColumns& columns);

}  // namespace eomgen::identify
