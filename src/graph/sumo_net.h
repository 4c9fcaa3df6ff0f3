#pragma once
// The part of a SUMO .net.xml that fleetplay uses, read with pugixml: junctions that are
// not internal, and the normal edges a taxi may drive on.
#include <string>
#include <vector>

namespace fleetplay {

struct NetJunction {
  std::string id;
  double x = 0, y = 0;  // SUMO network coordinates (metres)
};

struct NetEdge {
  std::string id;
  int from = -1, to = -1;  // indices into SumoNet::junctions
  double length_m = 0;     // lane length (the longest lane)
  double speed_ms = 0;     // lane speed limit (the fastest lane)
};

// A turn SUMO lets the vehicle class drive: from the end of one normal edge into another,
// over a permitted lane of each. The passage is the time on the junction's internal lanes
// at their speed limit (the fastest of the lane pairs when several connect the two edges).
//
// signal_s is the mean wait at its traffic light (0 without one) for a vehicle arriving at a
// uniformly random time of the cycle: each span of the cycle the link is not green (red,
// yellow, red-yellow) of d seconds in a cycle of C waits d / 2 on average with probability
// d / C, d^2 / (2 C) in all. SUMO's router leaves it out; the vehicles do not.
struct NetConnection {
  int from_edge = -1, to_edge = -1;  // indices into SumoNet::edges
  double passage_s = 0;
  double signal_s = 0;
};

// The net's <location>: how network x/y relate to the original (e.g. lon/lat) coordinates.
struct NetLocation {
  double offset_x = 0, offset_y = 0;  // netOffset: net = projected + offset
  std::string proj;                    // projParameter ("!" = not georeferenced)
};

struct SumoNet {
  std::string path;
  NetLocation location;
  std::vector<NetJunction> junctions;
  std::vector<NetEdge> edges;
  std::vector<NetConnection> connections;  // one per (from_edge, to_edge), in file order
  int skipped_internal_edges = 0;   // function="internal", "crossing", "walkingarea", ...
  int skipped_forbidden_edges = 0;  // no lane allows the vehicle class
  int signalled_connections = 0;    // connections with a traffic light and a cycle to read
  int replaced_programs = 0;        // lights whose net program a later-loaded one replaced
};

// An XML file's text and the name its errors give.
struct XmlText {
  std::string name, text;
};

// Reads junctions and the edges usable by `vehicle_class` (SUMO's allow/disallow rules on
// every lane). Throws InputError naming the file and line on unreadable or malformed input.
// `program_files`: files SUMO loads after the net (a configuration's additional files) whose
// <tlLogic> programs replace the net's: SUMO runs the program loaded last for each light.
SumoNet read_sumo_net(const std::string& path, const std::string& vehicle_class = "taxi",
                      const std::vector<std::string>& program_files = {});

// Same, from XML text in memory; `name` is used in error messages.
SumoNet parse_sumo_net(std::string xml, const std::string& name, const std::string& vehicle_class = "taxi",
                       const std::vector<XmlText>& programs = {});

// SUMO's permission rule for one lane: allow (if given) lists the permitted classes,
// otherwise disallow lists the forbidden ones; "all" stands for every class.
bool lane_permits(const char* allow, const char* disallow, const std::string& vehicle_class);

}  // namespace fleetplay
