// identify --plot: measured against predicted torque, one plot per joint, as a LaTeX document
// of pgfplots axes on one page (compiled by cli/pdflatex.hpp; a PNG is that page rasterized).
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "model/text.hpp"

namespace eomgen::emit {

/// At most this many points per curve: a longer log is drawn every k-th sample.
constexpr Eigen::Index torque_plot_points = 1500;

/// The document: for each joint (its name from `joints`, escaped) the measured torque (a column
/// of `measured`, a row per sample) in grey and the predicted one in blue, against `t` (s; the
/// sample's index where `t` is empty), titled by `title` (a file name, escaped).
std::string torque_plot_latex(const std::vector<model::Text>& joints, const Eigen::VectorXd& t, const Eigen::MatrixXd& measured,
                              const Eigen::MatrixXd& predicted, const model::Text& title);

}  // namespace eomgen::emit
