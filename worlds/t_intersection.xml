<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's world: a stop-controlled T-intersection. Junction at the
     origin, the through road along x (eastbound lane y = -1.75, westbound
     y = +1.75), the stem road to the south (northbound x = +1.75 is the ego's
     lane). Schema: worlds/README.md. Every number here is the documented
     default unless the comment says otherwise. -->
<world name="t_intersection" version="1">
  <lanes>
    <lane id="through_east" width="3.5" through="true" points="-100,-1.75 100,-1.75"/>
    <lane id="through_west" width="3.5" through="true" points="100,1.75 -100,1.75"/>
    <lane id="stem_north" width="3.5" points="1.75,-100 1.75,-3.5"/>
    <lane id="stem_south" width="3.5" points="-1.75,-3.5 -1.75,-100"/>
  </lanes>

  <junction x="0" y="0" yaw="0" length="7" width="7"/>
  <stop_line x1="0" y1="-6" x2="3.5" y2="-6"/>

  <routes arc_step="0.5">
    <!-- The ego: up the stem, stop at the line, turn left onto the westbound lane. -->
    <route id="ego_left" role="ego" width="3.5">
      <point x="1.75" y="-40"/>
      <point x="1.75" y="-3.5"/>
      <arc x="-3.5" y="1.75" cx="-3.5" cy="-3.5"/>
      <point x="-25" y="1.75"/>
    </route>
    <!-- Alternative ego route: turn right onto the eastbound lane (ego route="ego_right"). -->
    <route id="ego_right" role="ego" width="3.5">
      <point x="1.75" y="-40"/>
      <point x="1.75" y="-6.75"/>
      <arc x="6.75" y="-1.75" cx="6.75" cy="-6.75"/>
      <point x="25" y="-1.75"/>
    </route>
    <!-- Rivals: straight both ways, and turning from the through road down the stem. -->
    <route id="east_straight" role="rival" weight="0.4" width="2.8">
      <point x="-100" y="-1.75"/>
      <point x="100" y="-1.75"/>
    </route>
    <route id="west_straight" role="rival" weight="0.4" width="2.8">
      <point x="100" y="1.75"/>
      <point x="-100" y="1.75"/>
    </route>
    <route id="east_right_stem" role="rival" weight="0.1" width="2.8">
      <point x="-100" y="-1.75"/>
      <point x="-6.75" y="-1.75"/>
      <arc x="-1.75" y="-6.75" cx="-6.75" cy="-6.75"/>
      <point x="-1.75" y="-100"/>
    </route>
    <route id="west_left_stem" role="rival" weight="0.1" width="2.8">
      <point x="100" y="1.75"/>
      <point x="3.5" y="1.75"/>
      <arc x="-1.75" y="-3.5" cx="3.5" cy="-3.5"/>
      <point x="-1.75" y="-100"/>
    </route>
  </routes>

  <!-- Present only for visibility "no": building blocks on both corners of the
       stem and two parked cars on the south shoulder each side. From the stop
       line the ego sees ~27% of the through road, ~40% after edging 2 m, all
       of it after 4 m. -->
  <occluders visibility="no">
    <building x="-25" y="-26" yaw="0" length="40" width="40" height="10"/>
    <building x="25" y="-26" yaw="0" length="40" width="40" height="10"/>
    <parked_car x="-9.25" y="-4.6" yaw="0" length="4.5" width="1.8" height="1.5"/>
    <parked_car x="-14.75" y="-4.6" yaw="0" length="4.5" width="1.8" height="1.5"/>
    <parked_car x="9.25" y="-4.6" yaw="3.14159265" length="4.5" width="1.8" height="1.5"/>
    <parked_car x="14.75" y="-4.6" yaw="3.14159265" length="4.5" width="1.8" height="1.5"/>
  </occluders>

  <environments>
    <visibility name="no"/>
    <visibility name="yes"/>
    <density name="low" vehicles="5"/>
    <density name="med" vehicles="15"/>
    <density name="high" vehicles="40"/>
    <behavior name="cautious" speed_min_kmh="5" speed_max_kmh="10" headway_s="2.0" min_gap_m="3.0"
              accel_mps2="1.0" comfortable_braking_mps2="1.5" max_braking_mps2="4.0"
              reaction_delay_s="0.3" accel_exponent="4"/>
    <behavior name="normal" speed_min_kmh="20" speed_max_kmh="25" headway_s="1.5" min_gap_m="2.0"
              accel_mps2="1.5" comfortable_braking_mps2="2.0" max_braking_mps2="6.0"
              reaction_delay_s="0.5" accel_exponent="4"/>
    <behavior name="aggressive" speed_min_kmh="80" speed_max_kmh="90" headway_s="0.8" min_gap_m="1.0"
              accel_mps2="3.0" comfortable_braking_mps2="3.0" max_braking_mps2="9.0"
              reaction_delay_s="1.0" accel_exponent="4"/>
  </environments>

  <traffic rival_length_m="4.5" rival_width_m="1.8" rival_height_m="1.5"
           spawn_clearance_m="3" spawn_attempts="200" lookahead_m="80"
           yield_ego_speed_mps="0"/>

  <perception at_distance_m="10" ego_at_distance_m="1.5"
              cautious_max_kmh="15" aggressive_min_kmh="30"
              visibility_threshold="0.4" sensor_range_m="50" sample_spacing_m="2" sample_range_m="50"
              eye_forward_m="0.3" eye_left_m="0.4" eye_height_m="1.2"
              position_noise_m="0.3" speed_noise_mps="0.5"/>

  <ego route="ego_left" start_before_line_m="10" start_speed_kmh="0" go_speed_kmh="25"
       creep_speed_kmh="5" approach_braking_mps2="2.5" speed_gain="2" stopped_speed_mps="0.05" stop_line_window_m="1"
       length_m="4.5" width_m="1.8" height_m="1.5" wheelbase_m="2.7" max_steer_rad="0.6"
       max_steer_rate="1" max_accel_mps2="2.5" max_braking_mps2="8"
       lookahead_base_m="3" lookahead_gain_s="0.5"
       follow_headway_s="1.5" follow_min_gap_m="2.5" follow_braking_mps2="3" follow_heading_deg="35"/>

  <episode dt_s="0.05" max_time_s="30" deadlock_speed_mps="0.1" deadlock_time_s="10" goal_radius_m="4"/>

  <modia drop_after_unseen_s="1.0" stop_hold_s="1.5" decision_period_s="0"/>
</world>
