#include "overwatch/dds/type_hash.hpp"

#include <map>
#include <stdexcept>

namespace overwatch::dds {

namespace {

bool IsAlnum(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
}

// rmw's key=value; map; nullopt when malformed.
std::optional<std::map<std::string, std::string>> KeyValues(const std::vector<std::uint8_t>& data) {
  std::string text(data.begin(), data.end());
  const std::size_t last = text.find_last_not_of('\0');
  if (last != std::string::npos && last + 1 < text.size()) {
    if (text[last] != ';') return std::nullopt;  // NULs only after a complete pair
    text.resize(last + 1);
  }
  std::map<std::string, std::string> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t eq = text.find('=', at);
    const std::size_t end = text.find(';', at);
    if (eq == std::string::npos || end == std::string::npos || eq > end || eq == at) {
      return std::nullopt;
    }
    const std::string key = text.substr(at, eq - at);
    for (char c : key) {
      if (!IsAlnum(c)) return std::nullopt;
    }
    out[key] = text.substr(eq + 1, end - eq - 1);
    at = end + 1;
  }
  return out;
}

}  // namespace

bool IsRihs01(std::string_view type_hash) {
  constexpr std::string_view kPrefix = "RIHS01_";
  if (type_hash.size() != kPrefix.size() + 64 || type_hash.substr(0, kPrefix.size()) != kPrefix) {
    return false;
  }
  for (char c : type_hash.substr(kPrefix.size())) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

std::vector<std::uint8_t> TypeHashUserData(std::string_view type_hash) {
  if (type_hash.empty()) return {};
  if (!IsRihs01(type_hash)) {
    throw std::invalid_argument("type hash \"" + std::string(type_hash) +
                                "\" is not RIHS01_ and 64 lowercase hex digits");
  }
  const std::string text = "typehash=" + std::string(type_hash) + ";";
  return {text.begin(), text.end()};
}

std::optional<std::string> TypeHashOf(const std::vector<std::uint8_t>& user_data) {
  const auto map = KeyValues(user_data);
  if (!map) return std::nullopt;
  const auto it = map->find("typehash");
  if (it == map->end() || !IsRihs01(it->second)) return std::nullopt;
  return it->second;
}

}  // namespace overwatch::dds
