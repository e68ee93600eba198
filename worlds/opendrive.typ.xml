<?xml version="1.0" encoding="UTF-8"?>
<!-- The netconvert type map efsim import uses for an OpenDRIVE map: which OpenDRIVE
     lane types become SUMO lanes (and so world lanes and routes). Cars only:
     driving lanes and their variants are kept, everything a car does not
     drive on (sidewalks, shoulders, borders, medians, rails, bikes) is
     discarded. Speeds and widths are netconvert's defaults for these types;
     the importer takes lane widths from the map itself. -->
<types>
    <type id="driving"    priority="1" speed="13.89" width="3.65" disallow="pedestrian bicycle rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="stop"       priority="1" speed="13.89" width="3.65" disallow="pedestrian bicycle rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="entry"      priority="1" speed="22.22" width="3.65" disallow="pedestrian bicycle rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="exit"       priority="1" speed="22.22" width="3.65" disallow="pedestrian bicycle rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="onRamp"     priority="1" speed="22.22" width="3.65" disallow="pedestrian bicycle rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="offRamp"    priority="1" speed="22.22" width="3.65" disallow="pedestrian bicycle rail rail_urban rail_electric rail_fast tram ship"/>
    <type id="parking"    priority="0" speed="1.39"  width="2.50" disallow="all" discard="true"/>
    <type id="sidewalk"   priority="0" speed="1.39"  width="2.00" disallow="all" discard="true"/>
    <type id="biking"     priority="0" speed="1.39"  width="1.50" disallow="all" discard="true"/>
    <type id="shoulder"   priority="0" speed="1.39"  width="1.00" disallow="all" discard="true"/>
    <type id="border"     priority="0" speed="1.39"  width="0.10" disallow="all" discard="true"/>
    <type id="median"     priority="0" speed="1.39"  width="0.10" disallow="all" discard="true"/>
    <type id="restricted" priority="0" speed="1.39"  width="3.65" disallow="all" discard="true"/>
    <type id="none"       priority="0" speed="1.39"  width="1.00" disallow="all" discard="true"/>
    <type id="rail"       priority="0" speed="1.39"  width="3.65" disallow="all" discard="true"/>
    <type id="tram"       priority="0" speed="1.39"  width="3.65" disallow="all" discard="true"/>
</types>
