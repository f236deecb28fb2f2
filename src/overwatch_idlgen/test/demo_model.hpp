#pragma once
// A hand-built model for the emitter tests: what idl_walk.c would report for
//   demo_msgs/msg/Stamp.idl:   struct Stamp { int32 sec; };
//   demo_msgs/msg/Reading.idl: const uint32 LIMIT = 3;
//     module Reading_Constants { const uint8 MODE = 1; const string TAG = "t"; };
//     @topic struct Reading { Stamp stamp; string<8> name; string note; float values[3];
//       sequence<uint8> data; sequence<Stamp, 2> history; sequence<boolean> flags;
//       sequence<string> words; string<4> codes[2]; };
// (The walker rejects arrays of strings for fastddsgen's sake; the emitters handle them.)
#include "model.hpp"

namespace overwatch::idlgen::test {

inline ElementType PrimitiveType(Primitive p) {
  ElementType t;
  t.primitive = p;
  return t;
}

inline ElementType StringType(std::uint32_t bound = 0) {
  ElementType t;
  t.kind = ElementType::Kind::kString;
  t.string_bound = bound;
  return t;
}

inline ElementType StructType(const std::string& scoped) {
  ElementType t;
  t.kind = ElementType::Kind::kStruct;
  t.struct_name = scoped;
  return t;
}

inline Model DemoModel() {
  Model model;
  Struct stamp{"demo_msgs", "Stamp", "demo_msgs/msg/Stamp.idl", false,
               {{"sec", PrimitiveType(Primitive::kInt32)}}};
  Struct reading{"demo_msgs", "Reading", "demo_msgs/msg/Reading.idl", true, {}};
  reading.members = {
      {"stamp", StructType("demo_msgs::msg::Stamp")},
      {"name", StringType(8)},
      {"note", StringType()},
      {"values", PrimitiveType(Primitive::kFloat), Shape::kArray, 3},
      {"data", PrimitiveType(Primitive::kUint8), Shape::kSequence, 0},
      {"history", StructType("demo_msgs::msg::Stamp"), Shape::kSequence, 2},
      {"flags", PrimitiveType(Primitive::kBool), Shape::kSequence, 0},
      {"words", StringType(), Shape::kSequence, 0},
      {"codes", StringType(4), Shape::kArray, 2},
  };
  model.structs = {stamp, reading};
  model.constants = {
      {"demo_msgs", {}, "LIMIT", PrimitiveType(Primitive::kUint32), "3", reading.file},
      {"demo_msgs", {"Reading_Constants"}, "MODE", PrimitiveType(Primitive::kUint8), "1",
       reading.file},
      {"demo_msgs", {"Reading_Constants"}, "TAG", StringType(), "\"t\"", reading.file},
  };
  return model;
}

}  // namespace overwatch::idlgen::test
