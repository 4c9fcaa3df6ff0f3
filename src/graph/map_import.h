#pragma once
// `fleetplay import-map`: an OpenStreetMap extract cut to a lon/lat box and turned into a
// SUMO network fit for taxis, restricted to its largest strongly connected component.
#include <string>

#include "graph/street_graph.h"

namespace fleetplay {

struct GeoBox {
  double min_lon = 0, min_lat = 0, max_lon = 0, max_lat = 0;
};

// Parses "minLon,minLat,maxLon,maxLat"; throws InputError.
GeoBox parse_geo_box(const std::string& text);

struct MapImportOptions {
  std::string osm_path, out_path;
  GeoBox box;
  std::string netconvert = "netconvert";
};

struct MapImportReport {
  GeoBox data_bounds;         // what the OSM file covers
  GraphReport cut;            // the cut's graph before the restriction
  int nodes = 0, edges = 0;   // kept in the written net
};

// Pass 1: netconvert with taxi-fit options (passenger roads, one-way kept, junctions
// joined, geometry simplified, isolated edges removed) cut to the box. Pass 2: netconvert
// again keeping only the largest strongly connected component's edges, so the written net
// and the graph agree. Throws InputError for a missing file, a box outside the data, an
// empty cut or a missing netconvert.
MapImportReport import_map(const MapImportOptions& options);

// The lon/lat bounds of an OSM file (<bounds>, else the extent of its nodes).
GeoBox osm_data_bounds(const std::string& osm_path);

}  // namespace fleetplay
