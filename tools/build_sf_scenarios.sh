#!/usr/bin/env bash
# Builds the real San Francisco scenarios from ../shared/data into BUILD_DIR/sf (never into
# the repository: the data's licences and size keep it out):
#   sf-mission-small  a ~670 m x 670 m cut of the Mission (49 junctions, 120 edges), 3 taxis
#   sf-mission-large  a ~3.3 km x 2.7 km cut (775 junctions, 2268 edges), 15 taxis
#   sf-whole          the whole extract (1652 junctions, 4784 edges), 100 taxis
# each with per-hour demand estimated from all 537 cab traces. configs/sf-mission-*.toml
# point at the results.   Usage: tools/build_sf_scenarios.sh [BUILD_DIR] [SHARED_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build}
SHARED=${2:-../shared}
FLEETPLAY="$BUILD_DIR/fleetplay"
OSM="$SHARED/data/osm/sf_south_2014.osm"
CABS="$SHARED/data/cabspotting"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
[ -x "$FLEETPLAY" ] || { echo "build fleetplay first (tools/setup.sh): $FLEETPLAY missing" >&2; exit 2; }
[ -f "$OSM" ] && [ -d "$CABS" ] || { echo "the San Francisco data is not at $SHARED/data" >&2; exit 2; }
mkdir -p "$BUILD_DIR/sf"

build() {  # name bbox targets
  local name=$1 bbox=$2 targets=$3 out="$BUILD_DIR/sf/$1"
  echo "== $name"
  "$FLEETPLAY" import-map --osm "$OSM" --bbox="$bbox" --out "$out.net.xml"
  "$FLEETPLAY" import-trips --cabspotting "$CABS" --net "$out.net.xml" --out "$out.trips.csv"
  "$FLEETPLAY" demand --trips "$out.trips.csv" --net "$out.net.xml" --out "$out.demand" --targets "$targets"
}
build mission-small "-122.4228,37.7572,-122.4152,37.7632" "3,9,25"
build mission-large "-122.4330,37.7460,-122.3960,37.7700" "15,45,75"
build whole "-122.4461,37.7308,-122.3769,37.7743" "100,200,300"
echo "built the SF scenarios in $BUILD_DIR/sf; run e.g. $FLEETPLAY eval --config configs/sf-mission-small.toml --out out/sf-small"
