#pragma once

#include <string>
#include <vector>

namespace slamsim::harness {

// A self-contained HTML page (images embedded as data: URIs, the style inline), so a report
// opens from disk in any browser and can be mailed or archived as one file.
class HtmlPage {
 public:
  explicit HtmlPage(const std::string& title);

  void heading(int level, const std::string& text);
  void paragraph(const std::string& text);
  void image(const std::string& png_bytes, const std::string& alt);
  void table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows);
  void preformatted(const std::string& text);
  // Content folded away until clicked (long tables); close with endDetails().
  void beginDetails(const std::string& summary);
  void endDetails();

  std::string html() const;

 private:
  std::string title_;
  std::string body_;
};

std::string htmlEscape(const std::string& text);
std::string base64(const std::string& bytes);

}  // namespace slamsim::harness
