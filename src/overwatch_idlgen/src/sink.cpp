// The C side (idl_walk.c) reports the IDL through sink.h; this builds the model, runs the
// emitters and writes their files.
#include "sink.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <sstream>

#include "emit.hpp"
#include "model.hpp"

struct ovw_sink {
  overwatch::idlgen::Model model;
};

namespace overwatch::idlgen {

namespace {

std::vector<std::string> Split(const std::string& text, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (std::size_t at = text.find(sep); at != std::string::npos; at = text.find(sep, from)) {
    out.push_back(text.substr(from, at - from));
    from = at + sep.size();
  }
  out.push_back(text.substr(from));
  return out;
}

ElementType ToElementType(const ovw_type_t& t) {
  ElementType out;
  switch (t.kind) {
    case OVW_STRING:
      out.kind = ElementType::Kind::kString;
      out.string_bound = t.string_bound;
      return out;
    case OVW_STRUCT:
      out.kind = ElementType::Kind::kStruct;
      out.struct_name = t.struct_name;
      return out;
    case OVW_BOOL: out.primitive = Primitive::kBool; break;
    case OVW_OCTET: out.primitive = Primitive::kOctet; break;
    case OVW_INT8: out.primitive = Primitive::kInt8; break;
    case OVW_UINT8: out.primitive = Primitive::kUint8; break;
    case OVW_INT16: out.primitive = Primitive::kInt16; break;
    case OVW_UINT16: out.primitive = Primitive::kUint16; break;
    case OVW_INT32: out.primitive = Primitive::kInt32; break;
    case OVW_UINT32: out.primitive = Primitive::kUint32; break;
    case OVW_INT64: out.primitive = Primitive::kInt64; break;
    case OVW_UINT64: out.primitive = Primitive::kUint64; break;
    case OVW_FLOAT: out.primitive = Primitive::kFloat; break;
    case OVW_DOUBLE: out.primitive = Primitive::kDouble; break;
  }
  return out;
}

Shape ToShape(ovw_shape_t shape) {
  switch (shape) {
    case OVW_SINGLE: return Shape::kSingle;
    case OVW_ARRAY: return Shape::kArray;
    case OVW_SEQUENCE: return Shape::kSequence;
  }
  return Shape::kSingle;  // unreachable: the switch is exhaustive (-Wswitch)
}

// Writes text unless the file holds it already (an unchanged output keeps its time stamp).
bool WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  {
    std::ifstream existing(path, std::ios::binary);
    std::ostringstream old;
    old << existing.rdbuf();
    if (existing && old.str() == text) return true;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) std::cerr << "overwatch_idlgen: cannot write " << path.string() << "\n";
  return static_cast<bool>(out);
}

int Generate(const Model& model, const std::string& out_dir, const std::string& cpp_namespace,
             const std::string& parts) {
  const std::vector<std::string> problems = Validate(model);
  for (const std::string& p : problems) std::cerr << "overwatch_idlgen: " << p << "\n";
  if (!problems.empty()) return -1;
  const std::vector<std::string> names = Split(parts, ",");
  for (const std::string& part : names) {
    if (part != "mirrors" && part != "samples" && part != "fastdds" && part != "cyclone") {
      std::cerr << "overwatch_idlgen: -P " << parts << ": unknown part \"" << part
                << "\" (allowed: mirrors, samples, fastdds, cyclone)\n";
      return -1;
    }
  }
  bool ok = true;
  for (const OutputFile& file : Emit(model, Naming(cpp_namespace), names)) {
    ok = WriteFile(std::filesystem::path(out_dir) / file.path, file.text) && ok;
  }
  return ok ? 0 : -1;
}

}  // namespace

}  // namespace overwatch::idlgen

extern "C" {

ovw_sink_t* ovw_sink_create(void) { return new (std::nothrow) ovw_sink; }

void ovw_sink_destroy(ovw_sink_t* sink) { delete sink; }

void ovw_sink_add_struct(ovw_sink_t* sink, const char* scope, const char* name, const char* file,
                         bool topic) {
  overwatch::idlgen::Struct s;
  s.package = overwatch::idlgen::Split(scope, "::").front();
  s.name = name;
  s.file = file;
  s.topic = topic;
  sink->model.structs.push_back(std::move(s));
}

void ovw_sink_add_member(ovw_sink_t* sink, const char* name, ovw_type_t type, ovw_shape_t shape,
                         uint32_t size) {
  // The walker reports members right after their struct.
  sink->model.structs.back().members.push_back(overwatch::idlgen::Member{
      name, overwatch::idlgen::ToElementType(type), overwatch::idlgen::ToShape(shape), size});
}

void ovw_sink_add_constant(ovw_sink_t* sink, const char* scope, const char* name, ovw_type_t type,
                           const char* value, const char* file) {
  std::vector<std::string> modules = overwatch::idlgen::Split(scope, "::");
  overwatch::idlgen::Constant c;
  c.package = modules.front();
  c.modules.assign(modules.begin() + 2, modules.end());  // below <package>::msg
  c.name = name;
  c.type = overwatch::idlgen::ToElementType(type);
  c.value = value;
  c.file = file;
  sink->model.constants.push_back(std::move(c));
}

int ovw_sink_generate(ovw_sink_t* sink, const char* out_dir, const char* cpp_namespace,
                      const char* parts) {
  try {
    return overwatch::idlgen::Generate(sink->model, out_dir, cpp_namespace, parts);
  } catch (const std::exception& e) {
    std::cerr << "overwatch_idlgen: " << e.what() << "\n";
    return -1;
  }
}

}  // extern "C"
