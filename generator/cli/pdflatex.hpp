// pdflatex for `eomgen report`: the tools checked before any work, and a document compiled in a
// temporary directory that nothing outlives (any signal that ends the process removes it too).
#pragma once

#include <string>

namespace eomgen::cli {

/// How long `report`'s pdflatex runs may take together, in seconds, unless --pdflatex-timeout says:
/// a report of the robots here compiles in seconds, a large structured form in a minute or two.
constexpr double default_pdflatex_timeout = 600;

/// Throws EmitError naming what is missing, and the Debian package that has it: pdflatex
/// (texlive-latex-base), kpsewhich (texlive-binaries) or pgfplots.sty (texlive-pictures); or
/// kpsewhich's taking longer than `timeout` seconds.
void check_latex_tools(double timeout = default_pdflatex_timeout);

/// The PDF that pdflatex makes of `tex` (run again while its log asks for a rerun, at most three
/// times), with SOURCE_DATE_EPOCH=0 unless set, so the same source gives the same bytes. On a
/// failure throws EmitError("report: pdflatex", the log's first error line and its line number).
/// Each run is a process group of its own: if the runs take longer than `timeout` seconds
/// together, the group is killed (pdflatex and whatever it started) and EmitError("report:
/// pdflatex", "did not finish within ...") thrown.
std::string compile_latex(const std::string& tex, double timeout = default_pdflatex_timeout);

/// Today's date as the report prints it under its title, "24 December 2026" (local time; the
/// date of SOURCE_DATE_EPOCH, in UTC, when that is set to a number of seconds, for a
/// reproducible document).
std::string today();

/// Throws EmitError if pdftoppm (poppler-utils), which pdf_to_png runs, is not on PATH.
void check_png_tools();

/// The first page of `pdf` as a PNG (pdftoppm at `dpi`), within `timeout` seconds.
std::string pdf_to_png(const std::string& pdf, int dpi = 110, double timeout = default_pdflatex_timeout);

}  // namespace eomgen::cli
