#!/usr/bin/env bash
# Imports an OpenStreetMap extract as a SUMO network InvDrive can drive on:
#   maps/import_osm.sh town.osm town.net.xml [extra netconvert options]
# Uses SUMO's OSM type map from Debian's sumo-tools (SUMO_HOME = /usr/share/sumo).
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 IN.osm OUT.net.xml [netconvert options]" >&2; exit 2; }
in=$1 out=$2
shift 2
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
typemap="$SUMO_HOME/data/typemap/osmNetconvert.typ.xml"
[ -f "$typemap" ] || { echo "$0: $typemap missing (install sumo-tools)" >&2; exit 2; }
netconvert --osm-files "$in" --type-files "$typemap" --geometry.remove true \
  --roundabouts.guess true --ramps.guess true --junctions.join true --tls.guess-signals true \
  --no-turnarounds true --offset.disable-normalization false "$@" -o "$out"
