#include "sumo_files/sumocfg.h"

#include <pugixml.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "util/input_error.h"

namespace fleetplay {
namespace fs = std::filesystem;

namespace {

pugi::xml_document read_config(const std::string& sumocfg) {
  if (!fs::exists(sumocfg)) throw InputError(sumocfg, 0, "cannot open the SUMO configuration");
  pugi::xml_document doc;
  if (!doc.load_file(sumocfg.c_str())) throw InputError(sumocfg, 0, "not a readable SUMO configuration (XML)");
  return doc;
}

}  // namespace

std::string sumocfg_option(const std::string& sumocfg, const std::string& option) {
  const pugi::xml_document doc = read_config(sumocfg);
  for (const pugi::xml_node section : doc.first_child().children())
    if (const pugi::xml_node o = section.child(option.c_str())) return o.attribute("value").value();
  return "";
}

double sumocfg_seconds(const std::string& sumocfg, const std::string& option, double fallback) {
  const std::string value = sumocfg_option(sumocfg, option);
  if (value.empty()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0' || !std::isfinite(v))
    throw InputError(sumocfg, 0, "option '" + option + "' = '" + value + "': expected a number of seconds");
  return v;
}

std::string sumocfg_net_file(const std::string& sumocfg) {
  const std::vector<std::string> nets = sumocfg_files(sumocfg, "net-file");
  if (nets.empty()) throw InputError(sumocfg, 0, "names no net-file (fleetplay plans on the configuration's net)");
  if (!fs::exists(nets[0])) throw InputError(sumocfg, 0, "names the net " + nets[0] + ", which does not exist");
  return nets[0];
}

std::vector<std::string> sumocfg_files(const std::string& sumocfg, const std::string& option) {
  const pugi::xml_document doc = read_config(sumocfg);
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
