// Names and messages written into report.md, errors.md and report.html are shown as they
// are: no Markdown or HTML of theirs takes effect (a link, an image, a table cell's end).
#include "shadeproof/harness/io_util.hpp"
#include "shadeproof/harness/reports.hpp"

#include <gtest/gtest.h>

#include <string>

namespace shadeproof::harness {
namespace {

const std::string kName = "a|b*c_[x](http://e/)<img src=y>`#!~&_z_";
const std::string kEscaped =
    "a\\|b\\*c\\_\\[x\\](http://e/)\\<img src=y\\>\\`\\#\\!\\~\\&\\_z\\_";

Summary summary_with_hostile_names() {
  Summary s;
  s.suite = "suite<script>";
  s.configurations = {{"truth", "the truth"}};
  SceneRecord scene;
  scene.name = kName;
  scene.file = "suite/" + kName + ".json";
  scene.error = "line 1\n| injected | row |";
  s.scenes.push_back(scene);
  tally(s);
  return s;
}

TEST(HarnessEscape, MarkdownShowsTextAsItIs) {
  EXPECT_EQ(markdown_escape(kName), kEscaped);
  EXPECT_EQ(markdown_escape("stiff_sliver_triangles"), "stiff_sliver_triangles");  // snake_case
  EXPECT_EQ(markdown_escape("two\nlines\x01"), "two lines\xEF\xBF\xBD");
}

TEST(HarnessEscape, EveryReportEscapesNames) {
  const Summary s = summary_with_hostile_names();
  for (const std::string& md : {markdown_report(s), errors_report(s)}) {
    EXPECT_EQ(md.find(kName), std::string::npos) << md;
    EXPECT_NE(md.find(kEscaped), std::string::npos) << md;
    EXPECT_EQ(md.find("\n| injected"), std::string::npos) << md;
    EXPECT_EQ(md.find("<script>"), std::string::npos) << md;
  }
  const std::string html = html_report(s);
  EXPECT_EQ(html.find("<img src=y>"), std::string::npos);
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;img src=y&gt;"), std::string::npos);
}

}  // namespace
}  // namespace shadeproof::harness
