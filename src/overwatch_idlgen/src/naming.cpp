#include "naming.hpp"

#include <cctype>

namespace overwatch::idlgen {

namespace {

std::string ReplaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

}  // namespace

Naming::Naming(std::string cpp_namespace) : namespace_(std::move(cpp_namespace)) {}

std::string Naming::IncludeDir() const { return ReplaceAll(namespace_, "::", "/"); }

std::string Naming::MacroPrefix() const {
  std::string out = ReplaceAll(namespace_, "::", "_");
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string Naming::Mirror(const std::string& struct_name) const {
  return "::" + namespace_ + "::" + ShortName(struct_name);
}

std::string Naming::MirrorHeader(const std::string& idl_file) const {
  return IncludeDir() + "/" + FileStem(idl_file) + ".hpp";
}

std::string FileStem(const std::string& idl_file) {
  const std::size_t dot = idl_file.rfind('.');
  return dot == std::string::npos ? idl_file : idl_file.substr(0, dot);
}

std::string ShortName(const std::string& scoped_name) {
  const std::size_t at = scoped_name.rfind("::");
  return at == std::string::npos ? scoped_name : scoped_name.substr(at + 2);
}

std::string PackageOf(const std::string& scoped_name) {
  return scoped_name.substr(0, scoped_name.find("::"));
}

std::string CppPrimitive(Primitive p) {
  switch (p) {
    case Primitive::kBool: return "bool";
    case Primitive::kOctet: return "std::uint8_t";
    case Primitive::kInt8: return "std::int8_t";
    case Primitive::kUint8: return "std::uint8_t";
    case Primitive::kInt16: return "std::int16_t";
    case Primitive::kUint16: return "std::uint16_t";
    case Primitive::kInt32: return "std::int32_t";
    case Primitive::kUint32: return "std::uint32_t";
    case Primitive::kInt64: return "std::int64_t";
    case Primitive::kUint64: return "std::uint64_t";
    case Primitive::kFloat: return "float";
    case Primitive::kDouble: return "double";
  }
  return "void";  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string MirrorElementType(const ElementType& type) {
  switch (type.kind) {
    case ElementType::Kind::kPrimitive: return CppPrimitive(type.primitive);
    case ElementType::Kind::kString: return "std::string";
    case ElementType::Kind::kStruct: return ShortName(type.struct_name);
  }
  return "void";  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string MirrorMemberType(const Member& member) {
  const std::string element = MirrorElementType(member.type);
  switch (member.shape) {
    case Shape::kSingle: return element;
    case Shape::kArray: return "std::array<" + element + ", " + std::to_string(member.size) + ">";
    case Shape::kSequence: return "std::vector<" + element + ">";
  }
  return element;  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string FastDdsType(const std::string& scoped_name) { return "::" + scoped_name; }

std::string CycloneType(const std::string& scoped_name) {
  return ReplaceAll(scoped_name, "::", "_");
}

}  // namespace overwatch::idlgen
