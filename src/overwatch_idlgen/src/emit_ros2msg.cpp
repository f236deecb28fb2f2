// ROS 2 .msg definition text per struct (rosbag2's "ros2msg" schema encoding, as an MCAP
// writer needs it), exposed as constexpr strings.
#include <set>

#include "emit.hpp"

namespace overwatch::idlgen {

namespace {

std::string MsgPrimitive(Primitive p) {
  switch (p) {
    case Primitive::kBool: return "bool";
    case Primitive::kOctet: return "byte";
    case Primitive::kInt8: return "int8";
    case Primitive::kUint8: return "uint8";
    case Primitive::kInt16: return "int16";
    case Primitive::kUint16: return "uint16";
    case Primitive::kInt32: return "int32";
    case Primitive::kUint32: return "uint32";
    case Primitive::kInt64: return "int64";
    case Primitive::kUint64: return "uint64";
    case Primitive::kFloat: return "float32";
    case Primitive::kDouble: return "float64";
  }
  return "";  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string MsgElementType(const ElementType& type) {
  switch (type.kind) {
    case ElementType::Kind::kPrimitive: return MsgPrimitive(type.primitive);
    case ElementType::Kind::kString:
      return type.string_bound > 0 ? "string<=" + std::to_string(type.string_bound) : "string";
    case ElementType::Kind::kStruct:
      return PackageOf(type.struct_name) + "/" + ShortName(type.struct_name);
  }
  return "";  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string MsgMemberType(const Member& m) {
  const std::string element = MsgElementType(m.type);
  switch (m.shape) {
    case Shape::kSingle: return element;
    case Shape::kArray: return element + "[" + std::to_string(m.size) + "]";
    case Shape::kSequence:
      return element + (m.size > 0 ? "[<=" + std::to_string(m.size) + "]" : "[]");
  }
  return element;  // unreachable: the switch is exhaustive (-Wswitch)
}

// The .msg text of one struct: the constants of its <Name>_Constants module, then its fields.
std::string MsgText(const Model& model, const Struct& s) {
  std::string out;
  for (const Constant& c : model.constants) {
    if (c.package != s.package || c.modules.size() != 1 || c.modules[0] != s.name + "_Constants") {
      continue;
    }
    out += MsgElementType(c.type) + " " + c.name + "=" + c.value + "\n";
  }
  for (const Member& m : s.members) out += MsgMemberType(m) + " " + m.name + "\n";
  return out;
}

void CollectDependencies(const Model& model, const Struct& s, std::set<std::string>& seen,
                         std::vector<const Struct*>& out) {
  for (const Member& m : s.members) {
    if (m.type.kind != ElementType::Kind::kStruct) continue;
    const Struct* used = model.Find(m.type.struct_name);
    if (used == nullptr || !seen.insert(used->ScopedName()).second) continue;
    out.push_back(used);
    CollectDependencies(model, *used, seen, out);
  }
}

}  // namespace

std::string Ros2MsgDefinition(const Model& model, const Struct& s) {
  std::string out = MsgText(model, s);
  std::set<std::string> seen{s.ScopedName()};
  std::vector<const Struct*> dependencies;
  CollectDependencies(model, s, seen, dependencies);
  for (const Struct* d : dependencies) {
    out += std::string(80, '=') + "\nMSG: " + d->package + "/msg/" + d->name + "\n";
    out += MsgText(model, *d);
  }
  return out;
}

std::string Ros2MsgHeaderText(const Model& model, const Naming& naming) {
  std::string out = GeneratedBanner("every IDL file") +
                    "// Ros2Msg<T>: the ROS 2 type name of T (\"pkg/msg/Name\") and its .msg\n"
                    "// definition with its dependencies, as rosbag2 records it (schema encoding\n"
                    "// \"ros2msg\"), and its REP-2011 type hash (\"RIHS01_<sha256>\", as ROS 2\n"
                    "// Jazzy computes it; endpoints announce it in USER_DATA).\n#pragma once\n#include <string_view>\n\n#include \"" +
                    naming.IncludeDir() + "/all.hpp\"\n\nnamespace " + naming.Namespace() +
                    " {\n\ntemplate <class T>\nstruct Ros2Msg;\n";
  for (const Struct& s : model.structs) {
    out += "\ntemplate <>\nstruct Ros2Msg<" + s.name + "> {\n";
    out += "  static constexpr std::string_view kName = \"" + s.package + "/msg/" + s.name +
           "\";\n";
    out += "  static constexpr std::string_view kDefinition = R\"ros2msg(" +
           Ros2MsgDefinition(model, s) + ")ros2msg\";\n";
    out += "  static constexpr std::string_view kTypeHash = \"" + Ros2TypeHash(model, s) +
           "\";\n};\n";
  }
  out += "\n}  // namespace " + naming.Namespace() + "\n";
  return out;
}

}  // namespace overwatch::idlgen
