#include "sumo_files/sumocfg.h"

#include <pugixml.hpp>

#include <filesystem>

#include "util/input_error.h"

namespace fleetplay {
namespace fs = std::filesystem;

std::vector<std::string> sumocfg_files(const std::string& sumocfg, const std::string& option) {
  if (!fs::exists(sumocfg)) throw InputError(sumocfg, 0, "cannot open the SUMO configuration");
  pugi::xml_document doc;
  if (!doc.load_file(sumocfg.c_str())) throw InputError(sumocfg, 0, "not a readable SUMO configuration (XML)");
  const fs::path base = fs::absolute(sumocfg).parent_path();
  const std::string value = doc.first_child().child("input").child(option.c_str()).attribute("value").value();
  std::vector<std::string> out;
  std::string item;
  for (size_t i = 0; i <= value.size(); ++i) {
    if (i == value.size() || value[i] == ',' || value[i] == ' ') {
      if (!item.empty()) out.push_back(fs::absolute(base / item).lexically_normal().string());
      item.clear();
    } else {
      item += value[i];
    }
  }
  return out;
}

std::vector<std::string> sumocfg_additional_files(const std::string& sumocfg) {
  std::vector<std::string> files = sumocfg_files(sumocfg, "additional-files");
  for (const std::string& f : files)
    if (!fs::exists(f)) throw InputError(sumocfg, 0, "lists the additional file " + f + ", which does not exist");
  return files;
}

}  // namespace fleetplay
