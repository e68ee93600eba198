<?xml version="1.0" encoding="UTF-8"?>
<!-- One lane each way on every arm (SUMO's 3.2 m lanes); the east-west road
     is the major road (priority 2), north and south are minor (priority 1). -->
<edges>
  <edge id="S2C" from="S" to="C" numLanes="1" priority="1" speed="13.89"/>
  <edge id="C2S" from="C" to="S" numLanes="1" priority="1" speed="13.89"/>
  <edge id="N2C" from="N" to="C" numLanes="1" priority="1" speed="13.89"/>
  <edge id="C2N" from="C" to="N" numLanes="1" priority="1" speed="13.89"/>
  <edge id="E2C" from="E" to="C" numLanes="1" priority="2" speed="13.89"/>
  <edge id="C2E" from="C" to="E" numLanes="1" priority="2" speed="13.89"/>
  <edge id="W2C" from="W" to="C" numLanes="1" priority="2" speed="13.89"/>
  <edge id="C2W" from="C" to="W" numLanes="1" priority="2" speed="13.89"/>
</edges>
