#include "security_refusal.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace overwatch::dds::detail {

namespace {

std::string Lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// The file the vendor's message is about, by the words both vendors use for each document.
std::filesystem::path Culprit(const SecurityOptions& s, const std::string& message) {
  const std::string m = Lower(message);
  const std::pair<const char*, const std::filesystem::path*> words[] = {
      {"governance", &s.governance},       {"permissions_ca", &s.permissions_ca},
      {"permission", &s.permissions},      {"private", &s.private_key},
      {"identity_ca", &s.identity_ca},     {"identity ca", &s.identity_ca},
      {"certificate", &s.certificate},     {"identity", &s.certificate},
  };
  for (const auto& [word, file] : words) {
    if (m.find(word) != std::string::npos) return *file;
  }
  return s.certificate.parent_path();
}

// Vendor log lines can span lines; the error is one line.
std::string OneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

}  // namespace

SecurityError SecurityRefusal(const SecurityOptions& security, std::string_view vendor,
                              const std::vector<std::string>& vendor_log) {
  // The vendor's line that names a document, else its first line.
  std::string why = vendor_log.empty() ? "participant creation failed" : OneLine(vendor_log.front());
  for (const auto& line : vendor_log) {
    if (Culprit(security, line) != security.certificate.parent_path()) {
      why = OneLine(line);
      break;
    }
  }
  return SecurityError(Culprit(security, why).string() + ": refused by " + std::string(vendor) +
                       " (enclave " + security.enclave + "): " + why);
}

}  // namespace overwatch::dds::detail
