// pdflatex for `eomgen report`: the tools checked before any work, and a document compiled in a
// temporary directory that nothing outlives (any signal that ends the process removes it too).
#pragma once

#include <string>

namespace eomgen::cli {

/// Throws EmitError naming what is missing, and the Debian package that has it: pdflatex
/// (texlive-latex-base), kpsewhich (texlive-binaries) or pgfplots.sty (texlive-pictures).
void check_latex_tools();

/// The PDF that pdflatex makes of `tex` (run again while its log asks for a rerun, at most three
/// times), with SOURCE_DATE_EPOCH=0 unless set, so the same source gives the same bytes. On a
/// failure throws EmitError("report: pdflatex", the log's first error line and its line number).
std::string compile_latex(const std::string& tex);

}  // namespace eomgen::cli
