// Self-contained HTML reports: base64 against the RFC 4648 vectors and raw bytes, escaping of
// markup characters, and a page whose images are data URIs and whose text cannot inject markup.
// Needs slam_core only.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "harness/report/HtmlPage.h"
#include "slam_core/io/PngImage.h"

namespace slamsim::harness {
namespace {

size_t countOf(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Base64Test, MatchesRfc4648TestVectors) {
  // RFC 4648 section 10: every padding case (0, 1 and 2 '=').
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

TEST(Base64Test, EncodesBinaryBytesIncludingNulAndHighBytes) {
  // PNG data holds NUL and bytes >= 0x80: neither may end the input or sign-extend.
  EXPECT_EQ(base64(std::string(1, '\0')), "AA==");
  EXPECT_EQ(base64(std::string("\0\xff\x10", 3)), "AP8Q");
  EXPECT_EQ(base64(std::string("\xff\xff\xff", 3)), "////");
  EXPECT_EQ(base64(std::string("\xfb\xef", 2)), "++8=");
  std::string all;
  for (int b = 0; b < 256; ++b) all += static_cast<char>(b);
  const std::string encoded = base64(all);
  EXPECT_EQ(encoded.size(), 344u);  // ceil(256 / 3) * 4
  EXPECT_EQ(encoded.substr(0, 20), "AAECAwQFBgcICQoLDA0O");
  EXPECT_EQ(encoded.substr(encoded.size() - 8), "/P3+/w==");
}

TEST(HtmlEscapeTest, EscapesMarkupCharacters) {
  EXPECT_EQ(htmlEscape("<b>\"x\" & y</b>"), "&lt;b&gt;&quot;x&quot; &amp; y&lt;/b&gt;");
  // '&' is escaped once, so an already escaped text shows as written rather than as its glyph.
  EXPECT_EQ(htmlEscape("&lt;"), "&amp;lt;");
  EXPECT_EQ(htmlEscape("plain text 12.5 %"), "plain text 12.5 %");
  EXPECT_EQ(htmlEscape(""), "");
}

TEST(HtmlPageTest, PageIsWellFormedAndEmbedsImagesAsDataUris) {
  const std::string png = core::encodePngGray8(2, 2, std::vector<std::uint8_t>{0, 255, 128, 7});
  HtmlPage page("Study <noise>");
  page.heading(1, "Results & plots");
  page.paragraph("mean < max");
  page.image(png, "ate \"against\" sigma");
  page.table({"key", "value"}, {{"<script>alert(1)</script>", "1"}, {"b", "2"}});
  page.beginDetails("every run");
  page.preformatted("a,b\n<c>,d\n");
  page.endDetails();
  const std::string html = page.html();

  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.substr(html.size() - 8), "</html>\n");
  EXPECT_NE(html.find("<title>Study &lt;noise&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<h1>Results &amp; plots</h1>"), std::string::npos);
  EXPECT_NE(html.find("<p>mean &lt; max</p>"), std::string::npos);

  // Every element that was opened is closed.
  for (const std::string tag : {"html", "head", "body", "table", "tr", "th", "td", "pre", "details",
                                "summary", "h1", "p", "title", "style"}) {
    EXPECT_EQ(countOf(html, "<" + tag + ">") + countOf(html, "<" + tag + " "),
              countOf(html, "</" + tag + ">"))
        << tag;
  }
  EXPECT_EQ(countOf(html, "<tr>"), 3u);  // header + 2 rows
  EXPECT_EQ(countOf(html, "<td>"), 4u);
  EXPECT_EQ(countOf(html, "<th>"), 2u);

  // The image is inline, so the page opens from disk or a mail on its own.
  EXPECT_EQ(countOf(html, "<img "), 1u);
  const size_t src = html.find("src=\"");
  ASSERT_NE(src, std::string::npos);
  const std::string prefix = "data:image/png;base64,";
  EXPECT_EQ(html.compare(src + 5, prefix.size(), prefix), 0);
  const size_t end = html.find('"', src + 5);
  EXPECT_EQ(html.substr(src + 5 + prefix.size(), end - src - 5 - prefix.size()), base64(png));
  EXPECT_NE(html.find("alt=\"ate &quot;against&quot; sigma\""), std::string::npos);

  // Cell and preformatted text cannot inject markup.
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("<td>&lt;script&gt;alert(1)&lt;/script&gt;</td>"), std::string::npos);
  EXPECT_NE(html.find("<pre>a,b\n&lt;c&gt;,d\n</pre>"), std::string::npos);
  EXPECT_NE(html.find("<details><summary>every run</summary>"), std::string::npos);
}

TEST(HtmlPageTest, EmptyPageIsStillAPage) {
  const std::string html = HtmlPage("empty").html();
  EXPECT_NE(html.find("<body>\n</body>"), std::string::npos);
  EXPECT_NE(html.find("<meta charset=\"utf-8\">"), std::string::npos);
}

}  // namespace
}  // namespace slamsim::harness
