#!/bin/sh
# Rebuilds worlds/four_way_stop.xml: the node/edge files -> an OpenDRIVE map
# (four_way.xodr, by SUMO's netconvert) -> efsim import (netconvert back to a
# SUMO network, then the importer) with the corner buildings and parked cars
# of four_way.poly.xml; the ego comes from the south (OpenDRIVE road 56 as
# netconvert numbers it), stops and turns left. Run from the checkout: sh worlds/sources/make_four_way.sh [build/efsim]
set -eu
EFSIM=${1:-build/efsim}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
src=worlds/sources
netconvert --node-files $src/four_way.nod.xml --edge-files $src/four_way.edg.xml --no-turnarounds true \
  --opendrive-output $src/four_way.xodr --no-warnings true
"$EFSIM" import --opendrive $src/four_way.xodr --poly $src/four_way.poly.xml --name four_way_stop --ego-from=-56 \
  --out worlds/four_way_stop.xml
