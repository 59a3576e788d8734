#include "emit/torque_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "emit/escape.hpp"

namespace eomgen::emit {

namespace {

/// "(x, y) (x, y) ..." of every `step`-th sample, for \addplot coordinates.
std::string coordinates(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, Eigen::Index column, Eigen::Index step) {
  std::string out;
  for (Eigen::Index s = 0; s < y.rows(); s += step)
    out += fmt::format("({:.6g},{:.6g}) ", t.size() > 0 ? t(s) : static_cast<double>(s), y(s, column));
  return out;
}

}  // namespace

std::string torque_plot_latex(const std::vector<model::Text>& joints, const Eigen::VectorXd& t, const Eigen::MatrixXd& measured,
                              const Eigen::MatrixXd& predicted, const model::Text& title) {
  const auto nv = static_cast<Eigen::Index>(joints.size());
  if (measured.cols() != nv || predicted.cols() != nv || predicted.rows() != measured.rows() || (t.size() > 0 && t.size() != measured.rows()))
    throw std::logic_error("torque_plot_latex: sizes of the joints, t and the torques disagree");
  const Eigen::Index step = std::max<Eigen::Index>(1, (measured.rows() + torque_plot_points - 1) / torque_plot_points);
  // One picture, each joint's axis placed below the last, so that they align whatever their tick labels.
  const double plot_height = 2.5, pitch = 3.2, page_height = 2.4 + pitch * static_cast<double>(nv);  // cm
  std::string out = fmt::format(
      "\\documentclass{{article}}\n\\usepackage{{pgfplots}}\n\\pgfplotsset{{compat=1.16}}\n"
      "\\setlength{{\\paperwidth}}{{18cm}}\\setlength{{\\paperheight}}{{{:.2f}cm}}\n"
      "\\setlength{{\\textwidth}}{{17cm}}\\setlength{{\\textheight}}{{{:.2f}cm}}\n"
      "\\setlength{{\\oddsidemargin}}{{-2.04cm}}\\setlength{{\\topmargin}}{{-2.34cm}}\n"
      "\\setlength{{\\headheight}}{{0pt}}\\setlength{{\\headsep}}{{0pt}}\\setlength{{\\parindent}}{{0pt}}\n"
      "\\pagestyle{{empty}}\n\\begin{{document}}\n\\centering\n{{\\small Torque, measured (grey) and predicted (blue): {}}}\\par\n"
      "\\begin{{tikzpicture}}\n",
      page_height, page_height - 0.8, escape::latex_text(title));
  const double first = t.size() > 0 ? t(0) : 0.0, last = t.size() > 0 ? t(t.size() - 1) : static_cast<double>(measured.rows() - 1);
  for (Eigen::Index j = 0; j < nv; ++j) {
    out += fmt::format(
        "\\begin{{axis}}[at={{(0,{:.2f}cm)}}, anchor=north west, width=15cm, height={:.1f}cm, scale only axis, xmin={:.6g}, xmax={:.6g}, "
        "ylabel={{{} (N m)}}, ylabel style={{font=\\footnotesize}}, ticklabel style={{font=\\footnotesize}}{}]\n",
        -pitch * static_cast<double>(j), plot_height, first, last, escape::latex_text(joints[static_cast<std::size_t>(j)], 24),
        j + 1 == nv ? (t.size() > 0 ? ", xlabel={t (s)}" : ", xlabel={sample}") : "");
    // The measured torque broad and light beneath, the prediction thin on it: both show where they agree.
    out += "\\addplot[black!30, line width=1.6pt, mark=none] coordinates {" + coordinates(t, measured, j, step) + "};\n";
    out += "\\addplot[blue, line width=0.5pt, mark=none] coordinates {" + coordinates(t, predicted, j, step) + "};\n";
    out += "\\end{axis}\n";
  }
  out += "\\end{tikzpicture}\n";
  out += "\\end{document}\n";
  return out;
}

}  // namespace eomgen::emit
