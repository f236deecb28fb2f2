// Structure-aware mutation for the YAML targets (linked into them; libFuzzer calls
// LLVMFuzzerCustomMutator instead of its own mutations). Two thirds of the time the input is
// parsed with yaml-cpp, one node is edited (a scalar replaced by an edge value, a map entry
// dropped, renamed or copied, a list entry dropped or repeated, a node replaced by a copy of
// another) and the document is emitted again: the result is valid YAML with the keys the
// loaders know, so it reaches their semantic checks. Otherwise, or when the input does not
// parse or the result does not fit max_size, libFuzzer's byte-level mutation runs (syntax
// errors, odd scalars). Deterministic in (input, seed).
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace {

// Values at the edges of what the loaders check: signs, zero, int32 and uint8 limits, the
// non-finite YAML spellings, underflow, overflow, types a number field must reject.
const char* const kEdgeScalars[] = {
    "0", "-0", "1", "-1", "0.5", "2", "3", "64", "65", "255", "256", "-256", "1e-320", "1e308",
    "-1e308", "1e309", "2147483647", "2147483648", "-2147483649", "4294967296", ".nan", ".inf",
    "-.inf", "0x10", "1_000", "~", "", "true", "no", "r4", "r_5", "4r", "stop", "pingpong",
    "a long value that no field takes, repeated, a long value that no field takes"};

struct Place {
  YAML::Node node;
  bool has_parent;    // false for the root
  YAML::Node parent;
  YAML::Node key;     // the key in a map parent
  std::size_t index;  // the index in a sequence parent
};

void Collect(const YAML::Node& node, bool has_parent, const YAML::Node& parent,
             const YAML::Node& key, std::size_t index, std::vector<Place>& out,
             std::vector<YAML::Node>& keys) {
  out.push_back({node, has_parent, parent, key, index});
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      keys.push_back(it->first);
      Collect(it->second, true, node, it->first, 0, out, keys);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) Collect(node[i], true, node, YAML::Node(), i, out, keys);
  }
}

template <typename T>
const T& Pick(std::minstd_rand& rng, const std::vector<T>& v) {
  return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
}

// A number nudged: times ten, a tenth, negated, plus or minus a little.
std::string Nudge(std::minstd_rand& rng, const std::string& scalar) {
  double v = 0;
  if (!YAML::convert<double>::decode(YAML::Node(scalar), v)) return "1";
  const double factors[] = {10, 0.1, -1, 1.0001, 0.9999, 1e6};
  const double offsets[] = {0.01, -0.01, 0.5, -0.5, 1e-7};
  const double r = std::uniform_int_distribution<int>(0, 1)(rng)
                       ? v * factors[std::uniform_int_distribution<int>(0, 5)(rng)]
                       : v + offsets[std::uniform_int_distribution<int>(0, 4)(rng)];
  return YAML::convert<double>::encode(r).Scalar();
}

// Edits the document once; false when nothing could be edited.
bool EditOnce(std::minstd_rand& rng, YAML::Node& root) {
  std::vector<Place> places;
  std::vector<YAML::Node> keys;
  Collect(root, false, YAML::Node(), YAML::Node(), 0, places, keys);
  const Place& p = Pick(rng, places);
  const int op = std::uniform_int_distribution<int>(0, 5)(rng);
  YAML::Node node = p.node;
  switch (op) {
    case 0:  // an edge scalar
      node = kEdgeScalars[std::uniform_int_distribution<std::size_t>(
          0, sizeof kEdgeScalars / sizeof kEdgeScalars[0] - 1)(rng)];
      return true;
    case 1:  // a nudged number (a scalar node) or any scalar of the document
      if (node.IsScalar()) {
        node = Nudge(rng, node.Scalar());
        return true;
      }
      [[fallthrough]];
    case 2: {  // a copy of another node of the document
      const Place& other = Pick(rng, places);
      if (other.node.is(root)) return false;
      node = YAML::Clone(other.node);
      return true;
    }
    case 3:  // drop this entry from its map or list
      if (!p.has_parent) return false;
      {
        YAML::Node parent = p.parent;
        return parent.IsMap() ? parent.remove(p.key) : parent.remove(p.index);
      }
    case 4:  // repeat it: in a list, appended; in a map, under another known key
      if (!p.has_parent) return false;
      if (p.parent.IsSequence()) {
        YAML::Node parent = p.parent;
        parent.push_back(YAML::Clone(node));
        return true;
      }
      if (keys.empty()) return false;
      {
        YAML::Node parent = p.parent;
        parent[YAML::Clone(Pick(rng, keys))] = YAML::Clone(node);
      }
      return true;
    default:  // rename the key it sits under
      if (!p.has_parent || !p.parent.IsMap() || keys.empty()) return false;
      {
        YAML::Node parent = p.parent;
        const YAML::Node value = YAML::Clone(node);
        parent.remove(p.key);
        parent[YAML::Clone(Pick(rng, keys))] = value;
      }
      return true;
  }
}

std::size_t Structural(std::uint8_t* data, std::size_t size, std::size_t max_size, unsigned seed) {
  std::minstd_rand rng(seed);
  try {
    YAML::Node root = YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
    if (!root.IsMap() && !root.IsSequence()) return 0;
    const int edits = std::uniform_int_distribution<int>(1, 3)(rng);
    bool edited = false;
    for (int i = 0; i < edits; ++i) edited = EditOnce(rng, root) || edited;
    if (!edited) return 0;
    YAML::Emitter out;
    out << root;
    if (!out.good() || out.size() > max_size || out.size() == 0) return 0;
    std::memcpy(data, out.c_str(), out.size());
    return out.size();
  } catch (const YAML::Exception&) {
    return 0;
  }
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned int seed) {
  if (seed % 3 != 0) {
    if (const std::size_t n = Structural(data, size, max_size, seed / 3)) return n;
  }
  return LLVMFuzzerMutate(data, size, max_size);
}
