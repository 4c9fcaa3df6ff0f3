#pragma once
// Reads one TOML table key by key, each checked against what it may hold; errors name the
// file, the line, the key and what was expected. finish() refuses every key not read, and
// lists the ones that were, so a typo is never silently ignored.
#include <toml++/toml.h>

#include <string>
#include <vector>

namespace fleetplay {

class TomlTableReader {
 public:
  // `where`: the table's dotted name ("scenario", "policies.rollout"; "" = the file's root).
  TomlTableReader(const toml::table& table, std::string file, std::string where);

  [[noreturn]] void fail(const toml::node& n, const std::string& key, const std::string& what) const;
  // The node of `key`, or nullptr; either way the key counts as known.
  const toml::node* get(const std::string& key);

  // Each reader leaves `out` as it is when the key is absent.
  void string(const std::string& key, std::string& out);
  // A string that must be one of `choices`.
  void choice(const std::string& key, std::string& out, const std::vector<std::string>& choices);
  void integer(const std::string& key, int& out, long lo, long hi);
  void boolean(const std::string& key, bool& out);
  void number(const std::string& key, double& out, double lo, double hi);
  // A number with no fraction, e.g. seconds on SUMO's 1-s steps (8 and 8.0 both pass).
  void whole_number(const std::string& key, double& out, double lo, double hi);
  void strings(const std::string& key, std::vector<std::string>& out);
  const toml::table* table(const std::string& key);

  // Throws for the first key of the table that was not read.
  void finish() const;

 private:
  long line_of(const toml::node& n) const;
  std::string qualified(const std::string& key) const;

  const toml::table& table_;
  std::string file_, where_;
  std::vector<std::string> known_;  // in the order read, for the message
};

}  // namespace fleetplay
