#include "model.hpp"

#include <algorithm>
#include <map>

namespace overwatch::idlgen {

namespace {

// ROS 2 names (and so the type-hash JSON, which does not escape) allow [A-Za-z0-9_/] only.
bool IsRosName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '/';
  });
}

}  // namespace

const Struct* Model::Find(const std::string& scoped_name) const {
  for (const Struct& s : structs) {
    if (s.ScopedName() == scoped_name) return &s;
  }
  return nullptr;
}

std::vector<std::string> Model::Files() const {
  std::vector<std::string> files;
  auto add = [&files](const std::string& file) {
    if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
  };
  for (const Struct& s : structs) add(s.file);
  for (const Constant& c : constants) add(c.file);
  return files;
}

std::vector<const Struct*> Model::StructsIn(const std::string& file) const {
  std::vector<const Struct*> out;
  for (const Struct& s : structs) {
    if (s.file == file) out.push_back(&s);
  }
  return out;
}

std::vector<std::string> Validate(const Model& model) {
  std::vector<std::string> problems;
  // The vendor-neutral structs share one namespace: a name may be declared once.
  std::map<std::string, const Struct*> by_name;
  for (const Struct& s : model.structs) {
    auto [it, inserted] = by_name.emplace(s.name, &s);
    if (!inserted) {
      problems.push_back(s.file + ": struct " + s.ScopedName() + ": the name " + s.name +
                         " is taken by " + it->second->ScopedName() + " (" + it->second->file +
                         ")");
    }
    for (const std::string& name : {s.package, s.name}) {
      if (!IsRosName(name)) {
        problems.push_back(s.file + ": struct " + s.ScopedName() + ": \"" + name +
                           "\" is not a ROS 2 name (allowed: A-Z a-z 0-9 _ /)");
      }
    }
    if (s.members.empty()) problems.push_back(s.file + ": struct " + s.ScopedName() + " is empty");
    for (const Member& m : s.members) {
      if (!IsRosName(m.name)) {
        problems.push_back(s.file + ": " + s.ScopedName() + ": member \"" + m.name +
                           "\" is not a ROS 2 name (allowed: A-Z a-z 0-9 _ /)");
      }
      if (m.type.kind == ElementType::Kind::kStruct && model.Find(m.type.struct_name) == nullptr) {
        problems.push_back(s.file + ": " + s.ScopedName() + "." + m.name + ": unknown type " +
                           m.type.struct_name);
      }
    }
  }
  return problems;
}

}  // namespace overwatch::idlgen
