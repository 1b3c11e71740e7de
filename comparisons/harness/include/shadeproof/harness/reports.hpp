// The reports written from a Summary: JUnit XML, Markdown, HTML, and the plot.
#pragma once

#include "shadeproof/harness/results.hpp"

#include <string>

namespace shadeproof::harness {

// One <testsuite> per scene, one <testcase> per gated pair (classname the scene, name
// "a vs b"); failures carry the numbers; skipped pairs are <skipped> with the reason; a
// scene that could not be loaded is one failing testcase "load".
std::string junit_xml(const Summary& summary);
// A summary short enough for a pull-request comment: totals, then failing pairs only.
std::string markdown_report(const Summary& summary);
// errors.md: error against the truth and run time for every scene and configuration, with
// each configuration's worst over the suite and the stiff_* scenes on their own: the
// report to publish (reports/suite/), where report.md is the gate's verdict.
std::string errors_report(const Summary& summary);
// The totals in one line, as report.md and `run` give them: "25 scenes, 120 gated pairs: 118
// passed, 0 warned, 0 failed, 2 skipped (skipped pairs are not passes)", and the scenes
// failed by a load error or a failed render no pair names, when there are any.
std::string totals_line(const Summary& summary);
// The full report; every link relative to the output directory, no external resource.
std::string html_report(const Summary& summary);

// Runs reports/tools/plot_error_time.py on out_dir/summary.json, writing out_dir/error_time.png
// and per-scene plots. Sets summary.plot (relative path) or summary.plot_message (why not).
void make_plots(const std::string& out_dir, Summary& summary);

// Writes the heatmap scale legend, summary.json, junit.xml, report.md and report.html into
// out_dir (the plot first, when `plot`).
void write_reports(const std::string& out_dir, Summary& summary, bool plot);

}  // namespace shadeproof::harness
