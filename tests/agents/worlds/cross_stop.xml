<?xml version="1.0" encoding="UTF-8"?>
<!-- Test world (issue 12): a four-arm cross junction at the origin, the paper's
     T plus a north arm. Two-way stop: the ego's arm (south) and the north arm
     are stop-controlled (the rivals' route north_straight has rule="stop", its
     stop line 6 m before the centre, 94 m along the route), the through road
     (east/west) has priority. Tests edit the rules by text replacement to
     make an all-way stop or a yield. -->
<world name="cross_stop" version="1">
  <lanes>
    <lane id="through_east" width="3.5" through="true" points="-100,-1.75 100,-1.75"/>
    <lane id="through_west" width="3.5" through="true" points="100,1.75 -100,1.75"/>
    <lane id="south_in" width="3.5" points="1.75,-100 1.75,-3.5"/>
    <lane id="south_out" width="3.5" points="-1.75,-3.5 -1.75,-100"/>
    <lane id="north_in" width="3.5" points="-1.75,100 -1.75,3.5"/>
    <lane id="north_out" width="3.5" points="1.75,3.5 1.75,100"/>
  </lanes>
  <junction x="0" y="0" yaw="0" length="7" width="7"/>
  <stop_line x1="0" y1="-6" x2="3.5" y2="-6"/>
  <routes arc_step="0.5">
    <route id="ego_left" role="ego" width="3.5">
      <point x="1.75" y="-40"/>
      <point x="1.75" y="-3.5"/>
      <arc x="-3.5" y="1.75" cx="-3.5" cy="-3.5"/>
      <point x="-25" y="1.75"/>
    </route>
    <route id="east_straight" role="rival" weight="0.3" rule="priority">
      <point x="-100" y="-1.75"/>
      <point x="100" y="-1.75"/>
    </route>
    <route id="west_straight" role="rival" weight="0.3">
      <point x="100" y="1.75"/>
      <point x="-100" y="1.75"/>
    </route>
    <route id="north_straight" role="rival" weight="0.4" rule="stop" stop_s_m="94">
      <point x="-1.75" y="100"/>
      <point x="-1.75" y="-100"/>
    </route>
  </routes>
  <occluders visibility="no">
    <building x="-25" y="-26" yaw="0" length="40" width="40" height="10"/>
    <building x="25" y="-26" yaw="0" length="40" width="40" height="10"/>
  </occluders>
  <environments>
    <visibility name="no"/>
    <visibility name="yes"/>
    <density name="none" vehicles="0"/>
    <density name="low" vehicles="5"/>
    <density name="high" vehicles="20"/>
    <behavior name="normal" speed_min_kmh="20" speed_max_kmh="25" headway_s="1.5" min_gap_m="2.0"
              accel_mps2="1.5" comfortable_braking_mps2="2.0" max_braking_mps2="6.0"
              reaction_delay_s="0.5" accel_exponent="4" critical_gap_s="4" stop_time_s="1"/>
    <behavior name="krauss" model="krauss" sigma="0.5" speed_min_kmh="20" speed_max_kmh="25" headway_s="1.0"
              min_gap_m="2.5" accel_mps2="2.6" comfortable_braking_mps2="4.5" max_braking_mps2="9.0"
              reaction_delay_s="0.5"/>
    <behavior name="aggressive" speed_min_kmh="80" speed_max_kmh="90" headway_s="0.8" min_gap_m="1.0"
              accel_mps2="3.0" comfortable_braking_mps2="3.0" max_braking_mps2="9.0"
              reaction_delay_s="1.0" accel_exponent="4"/>
  </environments>
  <traffic stop_speed_mps="0.1" stop_window_m="2"/>
</world>
