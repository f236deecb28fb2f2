// Fast DDS glue: vendor-neutral struct <-> fastddsgen class, and Binding<T> (the class and, for
// @topic structs, its TopicDataType). Contracts (fastdds_convert.hpp): ToWire copies into the
// wire object and throws InvalidSampleError for a string or sequence over its bound; FromWire
// moves strings and sequences out of the wire object.
#include "emit.hpp"

namespace overwatch::idlgen {

namespace {

using Kind = ElementType::Kind;

std::string Loop(const std::string& count, const std::string& body) {
  return "  for (std::size_t i = 0; i < " + count + "; ++i) " + body + "\n";
}

// Whether a member converts by assignment (primitives, unbounded strings, and arrays and
// sequences of them): std::array and std::vector on both sides.
bool Assignable(const Member& m) {
  return m.type.kind == Kind::kPrimitive ||
         (m.type.kind == Kind::kString && !m.type.IsBoundedString());
}

// One element's conversion; index is "" for a single member, "[i]" inside a loop.
std::string ToWireElement(const Struct& s, const Member& m, const std::string& index) {
  const std::string in = "in." + m.name + index;
  const std::string out = "out." + m.name + "()" + index;
  if (m.type.IsBoundedString()) {
    return "wire::CopyBounded(" + in + ", " + out + ", \"" + FieldLabel(s, m) + "\");";
  }
  return "ToWire(" + in + ", " + out + ");";
}

std::string FromWireElement(const Member& m, const std::string& index) {
  const std::string in = "in." + m.name + "()" + index;
  const std::string out = "out." + m.name + index;
  if (m.type.IsBoundedString()) return out + " = " + in + ".to_string();";
  return "FromWire(std::move(" + in + "), " + out + ");";
}

std::string ToWireMember(const Struct& s, const Member& m) {
  const std::string in = "in." + m.name;
  std::string text;
  if (m.shape == Shape::kSequence && m.size > 0) {
    text += "  wire::CheckSize(" + in + ".size(), " + std::to_string(m.size) + ", \"" +
            FieldLabel(s, m) + "\");\n";
  }
  if (Assignable(m)) return text + "  out." + m.name + "() = " + in + ";\n";
  switch (m.shape) {
    case Shape::kSingle: return text + "  " + ToWireElement(s, m, "") + "\n";
    case Shape::kArray: return text + Loop(std::to_string(m.size), ToWireElement(s, m, "[i]"));
    case Shape::kSequence:
      return text + "  out." + m.name + "().resize(" + in + ".size());\n" +
             Loop(in + ".size()", ToWireElement(s, m, "[i]"));
  }
  return text;  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string FromWireMember(const Member& m) {
  const std::string in = "in." + m.name + "()";
  const std::string out = "out." + m.name;
  if (m.type.kind == Kind::kPrimitive && m.shape == Shape::kSingle) {
    return "  " + out + " = " + in + ";\n";
  }
  if (Assignable(m)) return "  " + out + " = std::move(" + in + ");\n";
  switch (m.shape) {
    case Shape::kSingle: return "  " + FromWireElement(m, "") + "\n";
    case Shape::kArray: return Loop(std::to_string(m.size), FromWireElement(m, "[i]"));
    case Shape::kSequence:
      return "  " + out + ".resize(" + in + ".size());\n" +
             Loop(in + ".size()", FromWireElement(m, "[i]"));
  }
  return "";  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string ToWireSignature(const Naming& naming, const Struct& s) {
  return "void ToWire(const " + naming.Mirror(s) + "& in, " + FastDdsType(s.ScopedName()) +
         "& out)";
}

std::string FromWireSignature(const Naming& naming, const Struct& s) {
  return "void FromWire(" + FastDdsType(s.ScopedName()) + "&& in, " + naming.Mirror(s) +
         "& out)";
}

std::string BindingText(const Model& model, const Naming& naming, const Struct& s) {
  const std::string mirror = naming.Mirror(s);
  std::string out = "template <>\nstruct Binding<" + mirror + "> {\n";
  out += "  using Wire = " + FastDdsType(s.ScopedName()) + ";\n";
  if (s.topic) {
    out += "  static constexpr const char* kRos2TypeHash = \"" + Ros2TypeHash(model, s) + "\";\n";
  }
  if (s.topic) out += "  using PubSub = " + FastDdsType(s.ScopedName()) + "PubSubType;\n";
  out += "  static void ToWire(const " + mirror + "& in, Wire& out) {\n"
         "    ::overwatch::dds::fastdds::ToWire(in, out);\n  }\n";
  out += "  static void FromWire(Wire&& in, " + mirror + "& out) {\n"
         "    ::overwatch::dds::fastdds::FromWire(std::move(in), out);\n  }\n};\n\n";
  return out;
}

}  // namespace

std::string FastDdsGlueHeaderText(const Model& model, const Naming& naming) {
  std::string out = GeneratedBanner("every IDL file") +
                    "// Fast DDS: the vendor-neutral structs <-> the fastddsgen classes.\n"
                    "#pragma once\n#include <utility>\n\n#include \"fastdds_convert.hpp\"\n";
  for (const std::string& file : model.Files()) {
    const auto structs = model.StructsIn(file);
    if (structs.empty()) continue;
    bool topic = false;
    for (const Struct* s : structs) topic = topic || s->topic;
    out += "#include \"" + FileStem(file) + (topic ? "PubSubTypes.h" : ".h") + "\"\n";
  }
  out += "#include \"" + naming.IncludeDir() + "/all.hpp\"\n\n"
         "namespace overwatch::dds::fastdds {\n\n";
  for (const Struct& s : model.structs) {
    out += ToWireSignature(naming, s) + ";\n" + FromWireSignature(naming, s) + ";\n";
  }
  out += "\n";
  for (const Struct& s : model.structs) out += BindingText(model, naming, s);
  out += "}  // namespace overwatch::dds::fastdds\n";
  return out;
}

std::string FastDdsGlueSourceText(const Model& model, const Naming& naming) {
  std::string out = GeneratedBanner("every IDL file") + "#include \"" + naming.IncludeDir() +
                    "/fastdds_glue.hpp\"\n\n#include <cstddef>\n\n"
                    "namespace overwatch::dds::fastdds {\n";
  for (const Struct& s : model.structs) {
    out += "\n" + ToWireSignature(naming, s) + " {\n";
    for (const Member& m : s.members) out += ToWireMember(s, m);
    out += "}\n\n" + FromWireSignature(naming, s) + " {\n";
    for (const Member& m : s.members) out += FromWireMember(m);
    out += "}\n";
  }
  out += "\n}  // namespace overwatch::dds::fastdds\n";
  return out;
}

}  // namespace overwatch::idlgen
