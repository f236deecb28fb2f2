// Seeded sample makers for the tests: FillSample(rng, T&) sets every member of every struct to
// a value that differs from its default (numbers != 0, booleans true, strings and sequences not
// empty), bounded strings to exactly their bound, arrays in full, sequences to 1-8 elements
// (1-3 structs), never over their bound.
#include <algorithm>

#include "emit.hpp"

namespace overwatch::idlgen {

namespace {

constexpr std::uint32_t kMaxStringLength = 16;    // unbounded strings: 1-16 characters
constexpr std::uint32_t kMaxPrimitiveCount = 8;   // sequences of primitives and strings
constexpr std::uint32_t kMaxStructCount = 3;      // sequences of structs

// The statement that sets `target` (an element or a member) to a sample value.
std::string FillElement(const ElementType& type, const std::string& target) {
  switch (type.kind) {
    case ElementType::Kind::kPrimitive:
      return target + " = Number<" + CppPrimitive(type.primitive) + ">(rng);";
    case ElementType::Kind::kString:
      return target + " = Text(rng, " +
             (type.string_bound > 0 ? std::to_string(type.string_bound)
                                    : "Count(rng, " + std::to_string(kMaxStringLength) + ")") +
             ");";
    case ElementType::Kind::kStruct: return "FillSample(rng, " + target + ");";
  }
  return "";  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string FillMember(const Member& m) {
  const std::string target = "out." + m.name;
  switch (m.shape) {
    case Shape::kSingle: return "  " + FillElement(m.type, target) + "\n";
    case Shape::kArray:
      return "  for (auto&& e : " + target + ") " + FillElement(m.type, "e") + "\n";
    case Shape::kSequence: {
      std::uint32_t count = m.type.kind == ElementType::Kind::kStruct ? kMaxStructCount
                                                                      : kMaxPrimitiveCount;
      if (m.size > 0) count = std::min(count, m.size);
      return "  " + target + ".resize(Count(rng, " + std::to_string(count) + "));\n" +
             "  for (auto&& e : " + target + ") " + FillElement(m.type, "e") + "\n";
    }
  }
  return "";  // unreachable: the switch is exhaustive (-Wswitch)
}

constexpr const char* kHelpers = R"cpp(namespace {

// A value != 0 (true for bool) over the type's whole range; reals in +-[0.5, 100).
template <class T>
T Number(std::mt19937& rng) {
  if constexpr (std::is_same_v<T, bool>) {
    return true;
  } else if constexpr (std::is_floating_point_v<T>) {
    const T magnitude = std::uniform_real_distribution<T>(T(0.5), T(100))(rng);
    return std::bernoulli_distribution(0.5)(rng) ? magnitude : -magnitude;
  } else {
    using Wide = std::conditional_t<std::is_signed_v<T>, long long, unsigned long long>;
    const Wide v = std::uniform_int_distribution<Wide>(std::numeric_limits<T>::min(),
                                                       std::numeric_limits<T>::max())(rng);
    return v == 0 ? T(1) : static_cast<T>(v);
  }
}

// 1..max.
std::size_t Count(std::mt19937& rng, std::size_t max) {
  return std::uniform_int_distribution<std::size_t>(1, max)(rng);
}

// length lower-case letters.
std::string Text(std::mt19937& rng, std::size_t length) {
  std::string s(length, 'a');
  for (char& c : s) c = static_cast<char>('a' + std::uniform_int_distribution<int>(0, 25)(rng));
  return s;
}

}  // namespace

)cpp";

}  // namespace

std::string SamplesHeaderText(const Model& model, const Naming& naming) {
  std::string out = GeneratedBanner("every IDL file") +
                    "// For the tests: FillSample(rng, out) sets every member of out to a seeded\n"
                    "// value that differs from its default, within the IDL's bounds;\n"
                    "// overwatch::idl::Members<T> lists T's members (pointers, names) in IDL\n"
                    "// order.\n"
                    "#pragma once\n#include <array>\n#include <random>\n#include <tuple>\n\n"
                    "#include \"" + naming.IncludeDir() + "/all.hpp\"\n\nnamespace " +
                    naming.Namespace() + " {\n\n";
  for (const Struct& s : model.structs) {
    out += "void FillSample(std::mt19937& rng, " + s.name + "& out);\n";
  }
  out += "\n}  // namespace " + naming.Namespace() + "\n\n";
  // One namespace for every generated set, so tests can be generic over them.
  out += "namespace overwatch::idl {\n\ntemplate <class T>\nstruct Members;\n";
  for (const Struct& s : model.structs) {
    const std::string mirror = naming.Mirror(s);
    std::string pointers;
    std::string names;
    for (const Member& m : s.members) {
      pointers += std::string(pointers.empty() ? "" : ", ") + "&" + mirror + "::" + m.name;
      names += std::string(names.empty() ? "" : ", ") + "\"" + m.name + "\"";
    }
    out += "\ntemplate <>\nstruct Members<" + mirror + "> {\n";
    out += "  static constexpr auto kPointers = std::make_tuple(" + pointers + ");\n";
    out += "  static constexpr std::array<const char*, " + std::to_string(s.members.size()) +
           "> kNames{" + names + "};\n};\n";
  }
  out += "\n}  // namespace overwatch::idl\n";
  return out;
}

std::string SamplesSourceText(const Model& model, const Naming& naming) {
  std::string out = GeneratedBanner("every IDL file") + "#include \"" + naming.IncludeDir() +
                    "/samples.hpp\"\n\n#include <cstddef>\n#include <limits>\n#include <string>\n"
                    "#include <type_traits>\n\nnamespace " + naming.Namespace() + " {\n\n" +
                    kHelpers;
  for (const Struct& s : model.structs) {
    out += "void FillSample(std::mt19937& rng, " + s.name + "& out) {\n";
    for (const Member& m : s.members) out += FillMember(m);
    out += "}\n\n";
  }
  out += "}  // namespace " + naming.Namespace() + "\n";
  return out;
}

}  // namespace overwatch::idlgen
