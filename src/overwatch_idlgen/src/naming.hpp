#pragma once
// How IDL names map to C++ names, header paths and ROS 2 names. One place, so the emitters and
// the hand-written vendor code agree:
//   struct pkg::msg::Name in pkg/msg/File.idl
//     vendor-neutral  <namespace>::Name            in <namespace path>/pkg/msg/File.hpp
//     Fast DDS        ::pkg::msg::Name, ::pkg::msg::NamePubSubType  in pkg/msg/File.h,
//                                                                    pkg/msg/FilePubSubTypes.h
//     Cyclone DDS     pkg_msg_Name, pkg_msg_Name_desc               in pkg/msg/File.h
//     ROS 2           pkg/msg/Name (type), pkg/Name (a field's type in .msg text)
#include <string>

#include "model.hpp"

namespace overwatch::idlgen {

class Naming {
 public:
  explicit Naming(std::string cpp_namespace);  // "overwatch::msgs"

  const std::string& Namespace() const { return namespace_; }
  std::string IncludeDir() const;   // "overwatch/msgs"
  std::string MacroPrefix() const;  // "OVERWATCH_MSGS"

  // The vendor-neutral struct, fully qualified: "::overwatch::msgs::Image".
  std::string Mirror(const std::string& struct_name) const;
  std::string Mirror(const Struct& s) const { return Mirror(s.name); }
  // The mirror header of an IDL file: "overwatch/msgs/sensor_msgs/msg/Image.hpp".
  std::string MirrorHeader(const std::string& idl_file) const;

 private:
  std::string namespace_;
};

// "sensor_msgs/msg/Image.idl" -> "sensor_msgs/msg/Image" (no extension).
std::string FileStem(const std::string& idl_file);
// "pkg::msg::Name" -> "Name".
std::string ShortName(const std::string& scoped_name);
// "pkg::msg::Name" -> "pkg".
std::string PackageOf(const std::string& scoped_name);

std::string CppPrimitive(Primitive p);  // "std::uint8_t", "double", ...
// A member's C++ type in the vendor-neutral struct (struct names unqualified: same namespace).
std::string MirrorElementType(const ElementType& type);
std::string MirrorMemberType(const Member& member);

std::string FastDdsType(const std::string& scoped_name);  // "::pkg::msg::Name"
std::string CycloneType(const std::string& scoped_name);  // "pkg_msg_Name"

}  // namespace overwatch::idlgen
