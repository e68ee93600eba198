<?xml version="1.0" encoding="UTF-8"?>
<!-- Occluders of worlds/four_way_stop.xml (SUMO polygons, as polyconvert
     writes them; junction at (100,100)): a building on each corner and, like the paper's world, two
     parked cars on the south shoulder of the major road each side. -->
<additional>
  <poly id="building_sw" type="building" shape="54,54 94,54 94,94 54,94"/>
  <poly id="building_se" type="building" shape="106,54 146,54 146,94 106,94"/>
  <poly id="building_nw" type="building" shape="54,106 94,106 94,146 54,146"/>
  <poly id="building_ne" type="building" shape="106,106 146,106 146,146 106,146"/>
  <poly id="car_w1" type="parked_car" shape="88.5,95 93,95 93,96.8 88.5,96.8"/>
  <poly id="car_w2" type="parked_car" shape="83,95 87.5,95 87.5,96.8 83,96.8"/>
  <poly id="car_e1" type="parked_car" shape="107,95 111.5,95 111.5,96.8 107,96.8"/>
  <poly id="car_e2" type="parked_car" shape="112.5,95 117,95 117,96.8 112.5,96.8"/>
</additional>
