#pragma once
// The emitters: model -> C++ text, one function per generated file. Pure (no I/O), so unit tests
// check their output for hand-built models. The file layout under the output directory, per
// part (P = Naming::IncludeDir(), e.g. overwatch/msgs):
//   mirrors  include/P/<pkg>/msg/<File>.hpp  the structs, equality and constants of one IDL file
//            include/P/all.hpp               every mirror header
//            include/P/topic_types.hpp       X-macros over the @topic structs and all structs
//            include/P/ros2msg.hpp           ROS 2 .msg definition text per struct
//   samples  samples/P/samples.hpp, .cpp     FillSample(rng, T&) per struct (tests)
//   fastdds  fastdds/P/fastdds_glue.hpp, .cpp  ToWire/FromWire and Binding<T> (Fast DDS)
//   cyclone  cyclone/P/cyclone_glue.hpp, .cpp  ToWire/FromWire and Binding<T> (Cyclone DDS)
#include <string>
#include <vector>

#include "model.hpp"
#include "naming.hpp"

namespace overwatch::idlgen {

struct OutputFile {
  std::string path;  // relative to the output directory
  std::string text;
};

std::string MirrorHeaderText(const Model& model, const Naming& naming, const std::string& file);
std::string AllHeaderText(const Model& model, const Naming& naming);
std::string TopicTypesHeaderText(const Model& model, const Naming& naming);

// rosbag2's ros2msg schema of s: its constants and fields, then each struct it depends on (depth
// first, each once) after a line of 80 '=' and "MSG: pkg/msg/Name".
std::string Ros2MsgDefinition(const Model& model, const Struct& s);
std::string Ros2MsgHeaderText(const Model& model, const Naming& naming);

// REP-2011 type hash of s as ROS 2 Iron/Jazzy compute it (rosidl_generator_type_description):
// the one-line JSON of s's type description and of every struct it uses (sorted by ROS name,
// default values left out), and "RIHS01_" + its SHA-256 in lowercase hex (71 characters).
// Names must be [A-Za-z0-9_/] (Validate refuses others), so the JSON needs no escaping.
std::string Ros2TypeDescriptionJson(const Model& model, const Struct& s);
std::string Ros2TypeHash(const Model& model, const Struct& s);  // throws std::runtime_error

std::string SamplesHeaderText(const Model& model, const Naming& naming);
std::string SamplesSourceText(const Model& model, const Naming& naming);

std::string FastDdsGlueHeaderText(const Model& model, const Naming& naming);
std::string FastDdsGlueSourceText(const Model& model, const Naming& naming);

std::string CycloneGlueHeaderText(const Model& model, const Naming& naming);
std::string CycloneGlueSourceText(const Model& model, const Naming& naming);

// Every file of the named parts ("mirrors", "samples", "fastdds", "cyclone").
std::vector<OutputFile> Emit(const Model& model, const Naming& naming,
                             const std::vector<std::string>& parts);

// Shared by the emitters.
std::string GeneratedBanner(const std::string& what);
// "sender" -> "kSenderMaxLength" (string<N> members), "kSenderMaxSize" (bounded sequences).
std::string BoundConstantName(const Member& member);
// The member's element-type name inside error messages and loops: "Image.data".
std::string FieldLabel(const Struct& s, const Member& m);

}  // namespace overwatch::idlgen
