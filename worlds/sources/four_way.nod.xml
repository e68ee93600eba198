<?xml version="1.0" encoding="UTF-8"?>
<!-- A four-arm junction with a two-way stop: the east-west road has priority,
     the north and south arms stop (SUMO node type priority_stop). Source of
     worlds/four_way_stop.xml, see make_four_way.sh. The
     junction is at (100,100) so that no netconvert offset moves the map away
     from the polygons. -->
<nodes>
  <node id="C" x="100" y="100" type="priority_stop"/>
  <node id="N" x="100" y="200"/>
  <node id="S" x="100" y="0"/>
  <node id="E" x="200" y="100"/>
  <node id="W" x="0" y="100"/>
</nodes>
