#pragma once
// Files read once per process and shared: every policy built from the same model directory
// (or model library) holds the same object. One cache per call site's type and loader.
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace fleetplay {

template <class T, class Load>
std::shared_ptr<const T> load_once(const std::string& path, Load load) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const T>> cache;
  const std::string key = std::filesystem::weakly_canonical(path).string();
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, std::make_shared<const T>(load(path))).first;
  return it->second;
}

}  // namespace fleetplay
