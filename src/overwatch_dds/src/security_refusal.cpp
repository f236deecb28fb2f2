#include "security_refusal.hpp"

#include <algorithm>
#include <cctype>
#include <regex>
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

// Vendor log lines can span lines; the error is one line. Cyclone's security messages reach
// the log sink with the end of their first words cut off with the header ("l permissions: ");
// that stump goes.
std::string OneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  static const std::regex kStump("^[a-z]+ [a-z]+: ");
  return std::regex_replace(text, kStump, "", std::regex_constants::format_first_only);
}

}  // namespace

SecurityError SecurityRefusal(const SecurityOptions& security, std::string_view vendor,
                              const std::vector<std::string>& vendor_log) {
  // The vendor's line that names a document, else its first line.
  std::string why =
      vendor_log.empty() ? "participant creation failed" : OneLine(vendor_log.front());
  for (const auto& line : vendor_log) {
    if (Culprit(security, line) != security.certificate.parent_path()) {
      why = OneLine(line);
      break;
    }
  }
  const std::filesystem::path culprit = Culprit(security, why);
  if (culprit == security.certificate.parent_path()) {
    why += " (its certificate, key and signatures are sound: most likely the permissions do not "
           "grant this subject or domain)";
  }
  return SecurityError(culprit.string() + ": refused by " + std::string(vendor) + " (enclave " +
                       security.enclave + "): " + why);
}

}  // namespace overwatch::dds::detail
