// ROS 2 type hashes (REP-2011 "RIHS01", as rosidl_generator_type_description computes them for
// Iron and Jazzy): the hashable JSON text of a type description and its SHA-256. The research
// behind every rule here is docs/research/ros2_typehash.md; the published Jazzy values are
// checked in test/emit_typehash_test.cpp and in overwatch_dds's generated-types test.
#include <openssl/evp.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "emit.hpp"

namespace overwatch::idlgen {

namespace {

// type_description_interfaces/msg/FieldType: the base ids (shape offsets in FieldTypeId).
std::uint32_t BaseFieldTypeId(const ElementType& type) {
  switch (type.kind) {
    case ElementType::Kind::kStruct: return 1;                       // NESTED_TYPE
    case ElementType::Kind::kString: return type.IsBoundedString() ? 21 : 17;  // BOUNDED_STRING
    case ElementType::Kind::kPrimitive: break;
  }
  switch (type.primitive) {
    case Primitive::kInt8: return 2;
    case Primitive::kUint8: return 3;
    case Primitive::kInt16: return 4;
    case Primitive::kUint16: return 5;
    case Primitive::kInt32: return 6;
    case Primitive::kUint32: return 7;
    case Primitive::kInt64: return 8;
    case Primitive::kUint64: return 9;
    case Primitive::kFloat: return 10;
    case Primitive::kDouble: return 11;
    case Primitive::kBool: return 15;
    case Primitive::kOctet: return 16;  // BYTE
  }
  return 0;  // unreachable: the switch is exhaustive (-Wswitch)
}

// Arrays +48, bounded sequences +96, unbounded sequences +144.
std::uint32_t FieldTypeId(const Member& m) {
  const std::uint32_t base = BaseFieldTypeId(m.type);
  switch (m.shape) {
    case Shape::kSingle: return base;
    case Shape::kArray: return base + 48;
    case Shape::kSequence: return base + (m.size > 0 ? 96 : 144);
  }
  return base;  // unreachable: the switch is exhaustive (-Wswitch)
}

std::string RosTypeName(const std::string& scoped_name) {
  return PackageOf(scoped_name) + "/msg/" + ShortName(scoped_name);
}

std::string Quoted(const std::string& text) { return "\"" + text + "\""; }

// {"name": ..., "type": {"type_id": ..., "capacity": ..., "string_capacity": ...,
// "nested_type_name": ...}}; default_value is left out, as rosidl removes it before hashing.
std::string FieldJson(const Member& m) {
  const std::uint32_t capacity = m.shape == Shape::kSingle ? 0 : m.size;  // array N, bound N
  const std::string nested =
      m.type.kind == ElementType::Kind::kStruct ? RosTypeName(m.type.struct_name) : "";
  return "{\"name\": " + Quoted(m.name) + ", \"type\": {\"type_id\": " +
         std::to_string(FieldTypeId(m)) + ", \"capacity\": " + std::to_string(capacity) +
         ", \"string_capacity\": " + std::to_string(m.type.string_bound) +
         ", \"nested_type_name\": " + Quoted(nested) + "}}";
}

std::string IndividualJson(const Struct& s) {
  std::string out = "{\"type_name\": " + Quoted(s.package + "/msg/" + s.name) + ", \"fields\": [";
  for (std::size_t i = 0; i < s.members.size(); ++i) {
    out += (i > 0 ? ", " : "") + FieldJson(s.members[i]);
  }
  return out + "]}";
}

// Every struct s uses, directly or not, by ROS type name (std::set: sorted by code point, as
// rosidl's sorted()).
void CollectReferenced(const Model& model, const Struct& s, std::set<std::string>& names,
                       std::vector<const Struct*>& out) {
  for (const Member& m : s.members) {
    if (m.type.kind != ElementType::Kind::kStruct) continue;
    const Struct* used = model.Find(m.type.struct_name);
    if (used == nullptr || !names.insert(RosTypeName(used->ScopedName())).second) continue;
    out.push_back(used);
    CollectReferenced(model, *used, names, out);
  }
}

}  // namespace

std::string Ros2TypeDescriptionJson(const Model& model, const Struct& s) {
  std::set<std::string> names;
  std::vector<const Struct*> referenced;
  CollectReferenced(model, s, names, referenced);
  std::sort(referenced.begin(), referenced.end(), [](const Struct* a, const Struct* b) {
    return a->package + "/msg/" + a->name < b->package + "/msg/" + b->name;
  });
  std::string out = "{\"type_description\": " + IndividualJson(s) +
                    ", \"referenced_type_descriptions\": [";
  for (std::size_t i = 0; i < referenced.size(); ++i) {
    out += (i > 0 ? ", " : "") + IndividualJson(*referenced[i]);
  }
  return out + "]}";
}

std::string Ros2TypeHash(const Model& model, const Struct& s) {
  const std::string json = Ros2TypeDescriptionJson(model, s);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(json.data(), json.size(), digest, &size, EVP_sha256(), nullptr) != 1 ||
      size != 32) {
    throw std::runtime_error("SHA-256 of the type description of " + s.ScopedName() + " failed");
  }
  std::string out = "RIHS01_";
  char hex[3];
  for (unsigned int i = 0; i < size; ++i) {
    std::snprintf(hex, sizeof hex, "%02x", digest[i]);
    out += hex;
  }
  return out;
}

}  // namespace overwatch::idlgen
