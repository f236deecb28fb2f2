#pragma once
// The type model the emitters work from: what the IDL declares, in declaration order, with
// nothing of libidl left in it (idl_walk.c fills it through sink.h). Unit tests build models
// by hand.
#include <cstdint>
#include <string>
#include <vector>

namespace overwatch::idlgen {

enum class Primitive {
  kBool,
  kOctet,
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kFloat,
  kDouble,
};

// The element type of a member or a constant.
struct ElementType {
  enum class Kind { kPrimitive, kString, kStruct };
  Kind kind = Kind::kPrimitive;
  Primitive primitive = Primitive::kBool;  // kPrimitive
  std::uint32_t string_bound = 0;          // kString: 0 = unbounded
  std::string struct_name;                 // kStruct: IDL scoped name, "pkg::msg::Name"

  bool IsBoundedString() const { return kind == Kind::kString && string_bound > 0; }
};

enum class Shape { kSingle, kArray, kSequence };

struct Member {
  std::string name;
  ElementType type;
  Shape shape = Shape::kSingle;
  std::uint32_t size = 0;  // kArray: the element count; kSequence: the bound, 0 = unbounded
};

struct Struct {
  std::string package;  // "sensor_msgs" (declared in module sensor_msgs::msg)
  std::string name;     // "Image"
  std::string file;     // relative to the IDL root: "sensor_msgs/msg/Image.idl"
  bool topic = false;   // annotated @topic
  std::vector<Member> members;

  std::string ScopedName() const { return package + "::msg::" + name; }
};

struct Constant {
  std::string package;               // "overwatch_msgs"
  std::vector<std::string> modules;  // below <package>::msg, e.g. {"ReportSource_Constants"}
  std::string name;
  ElementType type;                  // a primitive or a string
  std::string value;                 // a literal without suffix: 167, 0.5, "text", true
  std::string file;
};

struct Model {
  std::vector<Struct> structs;  // declaration order: a struct follows what it uses
  std::vector<Constant> constants;

  const Struct* Find(const std::string& scoped_name) const;
  // The IDL files that declare a struct or a constant, in first-declared order.
  std::vector<std::string> Files() const;
  // The structs declared in file, in order.
  std::vector<const Struct*> StructsIn(const std::string& file) const;
};

// Problems the emitters cannot work around (a member of an undeclared struct type, two structs
// with one name); empty when the model is usable.
std::vector<std::string> Validate(const Model& model);

}  // namespace overwatch::idlgen
