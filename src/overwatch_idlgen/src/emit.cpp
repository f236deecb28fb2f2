// Which files each part writes (the layout is documented in emit.hpp).
#include <algorithm>

#include "emit.hpp"

namespace overwatch::idlgen {

std::vector<OutputFile> Emit(const Model& model, const Naming& naming,
                             const std::vector<std::string>& parts) {
  auto wanted = [&parts](const std::string& part) {
    return std::find(parts.begin(), parts.end(), part) != parts.end();
  };
  const std::string dir = naming.IncludeDir();
  std::vector<OutputFile> out;
  if (wanted("mirrors")) {
    for (const std::string& file : model.Files()) {
      out.push_back(
          {"include/" + naming.MirrorHeader(file), MirrorHeaderText(model, naming, file)});
    }
    out.push_back({"include/" + dir + "/all.hpp", AllHeaderText(model, naming)});
    out.push_back({"include/" + dir + "/topic_types.hpp", TopicTypesHeaderText(model, naming)});
    out.push_back({"include/" + dir + "/ros2msg.hpp", Ros2MsgHeaderText(model, naming)});
  }
  if (wanted("samples")) {
    out.push_back({"samples/" + dir + "/samples.hpp", SamplesHeaderText(model, naming)});
    out.push_back({"samples/" + dir + "/samples.cpp", SamplesSourceText(model, naming)});
  }
  if (wanted("fastdds")) {
    out.push_back({"fastdds/" + dir + "/fastdds_glue.hpp", FastDdsGlueHeaderText(model, naming)});
    out.push_back({"fastdds/" + dir + "/fastdds_glue.cpp", FastDdsGlueSourceText(model, naming)});
  }
  if (wanted("cyclone")) {
    out.push_back({"cyclone/" + dir + "/cyclone_glue.hpp", CycloneGlueHeaderText(model, naming)});
    out.push_back({"cyclone/" + dir + "/cyclone_glue.cpp", CycloneGlueSourceText(model, naming)});
  }
  return out;
}

}  // namespace overwatch::idlgen
