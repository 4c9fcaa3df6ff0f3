#!/usr/bin/env bash
# Regenerates nets/downtown.{nod,edg,net}.xml, the embedded default map (committed).
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
python3 tools/make_default_net.py nets
netconvert --node-files nets/downtown.nod.xml --edge-files nets/downtown.edg.xml \
  --output-file nets/downtown.net.xml --no-warnings true --sidewalks.guess false \
  --tls.guess false --output.street-names false
