// Cyclone DDS glue: vendor-neutral struct <-> idlc C struct, and Binding<T> (the C struct and,
// for @topic structs, its topic descriptor). Contracts (cyclone_convert.hpp): ToWire fills a C
// struct that BORROWS from the input (strings and sequences point into it, _release false) or
// from `scratch` (what has no storage of its own: C structs of a sequence, string pointers), for
// one dds_write; it throws InvalidSampleError for a string or sequence over its bound. FromWire
// copies out of a (loaned) C struct.
#include "emit.hpp"

namespace overwatch::idlgen {

namespace {

using Kind = ElementType::Kind;

std::string Loop(const std::string& count, const std::string& body) {
  return "  for (std::size_t i = 0; i < " + count + "; ++i) " + body + "\n";
}

// One element's conversion; index is "" for a single member, "[i]" inside a loop.
std::string ToWireElement(const Struct& s, const Member& m, const std::string& index) {
  const std::string in = "in." + m.name + index;
  const std::string out = "out." + m.name + index;
  switch (m.type.kind) {
    case Kind::kPrimitive: return out + " = " + in + ";";
    case Kind::kString:
      if (m.type.IsBoundedString()) {
        return "wire::CopyBounded(" + in + ", " + out + ", \"" + FieldLabel(s, m) + "\");";
      }
      return out + " = wire::Borrow(" + in + ");";
    case Kind::kStruct: return "ToWire(" + in + ", " + out + ", scratch);";
  }
  return "";  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string FromWireElement(const Member& m, const std::string& index) {
  const std::string in = "in." + m.name + index;
  const std::string out = "out." + m.name + index;
  switch (m.type.kind) {
    case Kind::kPrimitive: return out + " = " + in + ";";
    case Kind::kString:
      return out + " = wire::" + (m.type.IsBoundedString() ? "CopyBounded(" : "Copy(") + in + ");";
    case Kind::kStruct: return "FromWire(" + in + ", " + out + ");";
  }
  return "";  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string ToWireSequence(const Struct& s, const Member& m) {
  const std::string in = "in." + m.name;
  const std::string out = "out." + m.name;
  std::string text;
  if (m.size > 0) {
    text += "  wire::CheckSize(" + in + ".size(), " + std::to_string(m.size) + ", \"" +
            FieldLabel(s, m) + "\");\n";
  }
  switch (m.type.kind) {
    case Kind::kPrimitive:
      if (m.type.primitive == Primitive::kBool) {  // std::vector<bool> has no bool array
        return text + "  wire::BorrowBools(" + in + ", " + out + ", scratch);\n";
      }
      return text + "  wire::Borrow(" + in + ", " + out + ");\n";
    case Kind::kString: return text + "  wire::BorrowStrings(" + in + ", " + out + ", scratch);\n";
    case Kind::kStruct:
      return text + "  {\n    auto* buffer = wire::Allocate(" + out + ", " + in +
             ".size(), scratch);\n  " + Loop(in + ".size()", "ToWire(" + in +
             "[i], buffer[i], scratch);") + "  }\n";
  }
  return text;  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string FromWireSequence(const Member& m) {
  const std::string in = "in." + m.name;
  const std::string out = "out." + m.name;
  switch (m.type.kind) {
    case Kind::kPrimitive: return "  wire::Copy(" + in + ", " + out + ");\n";
    case Kind::kString: return "  wire::CopyStrings(" + in + ", " + out + ");\n";
    case Kind::kStruct:
      return "  " + out + ".resize(" + in + "._length);\n" +
             Loop(in + "._length", "FromWire(" + in + "._buffer[i], " + out + "[i]);");
  }
  return "";  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string ToWireMember(const Struct& s, const Member& m) {
  const std::string in = "in." + m.name;
  switch (m.shape) {
    case Shape::kSingle: return "  " + ToWireElement(s, m, "") + "\n";
    case Shape::kArray:
      if (m.type.kind == Kind::kPrimitive) {
        return "  std::copy(" + in + ".begin(), " + in + ".end(), out." + m.name + ");\n";
      }
      return Loop(std::to_string(m.size), ToWireElement(s, m, "[i]"));
    case Shape::kSequence: return ToWireSequence(s, m);
  }
  return "";  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string FromWireMember(const Member& m) {
  const std::string in = "in." + m.name;
  switch (m.shape) {
    case Shape::kSingle: return "  " + FromWireElement(m, "") + "\n";
    case Shape::kArray:
      if (m.type.kind == Kind::kPrimitive) {
        return "  std::copy(std::begin(" + in + "), std::end(" + in + "), out." + m.name +
               ".begin());\n";
      }
      return Loop(std::to_string(m.size), FromWireElement(m, "[i]"));
    case Shape::kSequence: return FromWireSequence(m);
  }
  return "";  // unreachable: the switch is exhaustive (-Wswitch)
}

// Whether ToWire passes scratch on (nested structs) or allocates from it (sequences of
// strings or booleans).
bool UsesScratch(const Struct& s) {
  for (const Member& m : s.members) {
    if (m.type.kind == Kind::kStruct) return true;
    if (m.shape != Shape::kSequence) continue;
    if (m.type.kind == Kind::kString) return true;
    if (m.type.kind == Kind::kPrimitive && m.type.primitive == Primitive::kBool) return true;
  }
  return false;
}

std::string ToWireSignature(const Naming& naming, const Struct& s) {
  return "void ToWire(const " + naming.Mirror(s) + "& in, " + CycloneType(s.ScopedName()) +
         "& out, wire::Scratch& scratch)";
}

std::string FromWireSignature(const Naming& naming, const Struct& s) {
  return "void FromWire(const " + CycloneType(s.ScopedName()) + "& in, " + naming.Mirror(s) +
         "& out)";
}

std::string BindingText(const Model& model, const Naming& naming, const Struct& s) {
  const std::string mirror = naming.Mirror(s);
  const std::string wire = CycloneType(s.ScopedName());
  std::string out = "template <>\nstruct Binding<" + mirror + "> {\n";
  out += "  using Wire = " + wire + ";\n";
  if (s.topic) {
    out += "  static constexpr const char* kRos2TypeHash = \"" + Ros2TypeHash(model, s) + "\";\n";
  }
  if (s.topic) {
    out += "  static const dds_topic_descriptor_t& Descriptor() { return " + wire + "_desc; }\n";
  }
  out += "  static void ToWire(const " + mirror + "& in, Wire& out, wire::Scratch& scratch) {\n"
         "    ::overwatch::dds::cyclone::ToWire(in, out, scratch);\n  }\n";
  out += "  static void FromWire(const Wire& in, " + mirror + "& out) {\n"
         "    ::overwatch::dds::cyclone::FromWire(in, out);\n  }\n};\n\n";
  return out;
}

}  // namespace

std::string CycloneGlueHeaderText(const Model& model, const Naming& naming) {
  std::string out = GeneratedBanner("every IDL file") +
                    "// Cyclone DDS: the vendor-neutral structs <-> the idlc C structs.\n"
                    "#pragma once\n#include \"cyclone_convert.hpp\"\n";
  for (const std::string& file : model.Files()) {
    if (!model.StructsIn(file).empty()) out += "#include \"" + FileStem(file) + ".h\"\n";
  }
  out += "#include \"" + naming.IncludeDir() + "/all.hpp\"\n\n"
         "namespace overwatch::dds::cyclone {\n\n";
  for (const Struct& s : model.structs) {
    out += ToWireSignature(naming, s) + ";\n" + FromWireSignature(naming, s) + ";\n";
  }
  out += "\n";
  for (const Struct& s : model.structs) out += BindingText(model, naming, s);
  out += "}  // namespace overwatch::dds::cyclone\n";
  return out;
}

std::string CycloneGlueSourceText(const Model& model, const Naming& naming) {
  std::string out = GeneratedBanner("every IDL file") + "#include \"" + naming.IncludeDir() +
                    "/cyclone_glue.hpp\"\n\n#include <algorithm>\n#include <cstddef>\n"
                    "#include <iterator>\n\nnamespace overwatch::dds::cyclone {\n";
  for (const Struct& s : model.structs) {
    out += "\n" + ToWireSignature(naming, s) + " {\n";
    if (!UsesScratch(s)) out += "  (void)scratch;  // nothing here borrows from it\n";
    for (const Member& m : s.members) out += ToWireMember(s, m);
    out += "}\n\n" + FromWireSignature(naming, s) + " {\n";
    for (const Member& m : s.members) out += FromWireMember(m);
    out += "}\n";
  }
  out += "\n}  // namespace overwatch::dds::cyclone\n";
  return out;
}

}  // namespace overwatch::idlgen
