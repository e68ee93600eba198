<?xml version="1.0" encoding="UTF-8"?>
<!-- Imported by efsim import from map.net.xml: junction '1' (SUMO type priority) at (100.000,100.000) is the origin. Lanes and routes within 100.000 m; one route per connection, rule from the link state. Schema: worlds/README.md. -->
<world name="four_way_stop" version="1">
    <lanes>
        <lane id="-50_0" width="3.200" through="true" points="7.200,-1.600 99.987,-1.600"/>
        <lane id="-51_0" width="3.200" through="false" points="1.600,7.200 1.600,99.987"/>
        <lane id="-52_0" width="3.200" through="false" points="-1.600,-7.200 -1.600,-99.987"/>
        <lane id="-53_0" width="3.200" through="true" points="-7.200,1.600 -99.987,1.600"/>
        <lane id="-54_0" width="3.200" through="true" points="99.987,1.600 7.200,1.600"/>
        <lane id="-55_0" width="3.200" through="false" points="-1.600,99.987 -1.600,7.200"/>
        <lane id="-56_0" width="3.200" through="false" points="1.600,-99.987 1.600,-7.200"/>
        <lane id="-57_0" width="3.200" through="true" points="-99.987,-1.600 -7.200,-1.600"/>
    </lanes>
    <junction x="0.000" y="0.000" yaw="1.571" length="14.400" width="14.400"/>
    <stop_line x1="0.000" y1="-7.200" x2="3.200" y2="-7.200"/>
    <routes>
        <route id="ego" role="ego" width="3.200">
            <point x="1.600" y="-41.200"/>
            <point x="1.600" y="-7.200"/>
            <point x="1.050" y="-3.350"/>
            <point x="-0.600" y="-0.600"/>
            <point x="-3.350" y="1.050"/>
            <point x="-7.200" y="1.600"/>
            <point x="-32.200" y="1.600"/>
        </route>
        <route id="-54_0&gt;-51_0" role="rival">
            <point x="99.987" y="1.600"/>
            <point x="7.200" y="1.600"/>
            <point x="4.750" y="1.950"/>
            <point x="3.000" y="3.000"/>
            <point x="1.950" y="4.750"/>
            <point x="1.600" y="7.200"/>
            <point x="1.600" y="99.987"/>
        </route>
        <route id="-54_0&gt;-53_0" role="rival">
            <point x="99.987" y="1.600"/>
            <point x="7.200" y="1.600"/>
            <point x="-7.200" y="1.600"/>
            <point x="-99.987" y="1.600"/>
        </route>
        <route id="-54_0&gt;-52_0" role="rival" rule="yield" stop_s_m="92.787">
            <point x="99.987" y="1.600"/>
            <point x="7.200" y="1.600"/>
            <point x="3.350" y="1.050"/>
            <point x="3.200" y="0.960"/>
            <point x="0.600" y="-0.600"/>
            <point x="-1.050" y="-3.350"/>
            <point x="-1.600" y="-7.200"/>
            <point x="-1.600" y="-99.987"/>
        </route>
        <route id="-55_0&gt;-53_0" role="rival" rule="stop" stop_s_m="92.787">
            <point x="-1.600" y="99.987"/>
            <point x="-1.600" y="7.200"/>
            <point x="-1.950" y="4.750"/>
            <point x="-3.000" y="3.000"/>
            <point x="-4.750" y="1.950"/>
            <point x="-7.200" y="1.600"/>
            <point x="-99.987" y="1.600"/>
        </route>
        <route id="-55_0&gt;-52_0" role="rival" rule="stop" stop_s_m="92.787">
            <point x="-1.600" y="99.987"/>
            <point x="-1.600" y="7.200"/>
            <point x="-1.600" y="-7.200"/>
            <point x="-1.600" y="-99.987"/>
        </route>
        <route id="-55_0&gt;-50_0" role="rival" rule="stop" stop_s_m="92.787">
            <point x="-1.600" y="99.987"/>
            <point x="-1.600" y="7.200"/>
            <point x="-1.050" y="3.350"/>
            <point x="0.600" y="0.600"/>
            <point x="3.350" y="-1.050"/>
            <point x="7.200" y="-1.600"/>
            <point x="99.987" y="-1.600"/>
        </route>
        <route id="-57_0&gt;-52_0" role="rival">
            <point x="-99.987" y="-1.600"/>
            <point x="-7.200" y="-1.600"/>
            <point x="-4.750" y="-1.950"/>
            <point x="-3.000" y="-3.000"/>
            <point x="-1.950" y="-4.750"/>
            <point x="-1.600" y="-7.200"/>
            <point x="-1.600" y="-99.987"/>
        </route>
        <route id="-57_0&gt;-50_0" role="rival">
            <point x="-99.987" y="-1.600"/>
            <point x="-7.200" y="-1.600"/>
            <point x="7.200" y="-1.600"/>
            <point x="99.987" y="-1.600"/>
        </route>
        <route id="-57_0&gt;-51_0" role="rival" rule="yield" stop_s_m="92.787">
            <point x="-99.987" y="-1.600"/>
            <point x="-7.200" y="-1.600"/>
            <point x="-3.350" y="-1.050"/>
            <point x="-3.200" y="-0.960"/>
            <point x="-0.600" y="0.600"/>
            <point x="1.050" y="3.350"/>
            <point x="1.600" y="7.200"/>
            <point x="1.600" y="99.987"/>
        </route>
    </routes>
    <occluders visibility="no">
        <building x="-26.000" y="-26.000" yaw="0.000" length="40.000" width="40.000" height="10.000"/>
        <building x="26.000" y="-26.000" yaw="0.000" length="40.000" width="40.000" height="10.000"/>
        <building x="-26.000" y="26.000" yaw="0.000" length="40.000" width="40.000" height="10.000"/>
        <building x="26.000" y="26.000" yaw="0.000" length="40.000" width="40.000" height="10.000"/>
        <parked_car x="-9.250" y="-4.100" yaw="0.000" length="4.500" width="1.800" height="1.500"/>
        <parked_car x="-14.750" y="-4.100" yaw="0.000" length="4.500" width="1.800" height="1.500"/>
        <parked_car x="9.250" y="-4.100" yaw="0.000" length="4.500" width="1.800" height="1.500"/>
        <parked_car x="14.750" y="-4.100" yaw="0.000" length="4.500" width="1.800" height="1.500"/>
    </occluders>
    <environments>
        <visibility name="no"/>
        <visibility name="yes"/>
        <density name="low" vehicles="5"/>
        <density name="med" vehicles="15"/>
        <density name="high" vehicles="40"/>
        <behavior name="cautious" speed_min_kmh="5" speed_max_kmh="10" headway_s="2.0" min_gap_m="3.0" accel_mps2="1.0" comfortable_braking_mps2="1.5" max_braking_mps2="4.0" reaction_delay_s="0.3" accel_exponent="4"/>
        <behavior name="normal" speed_min_kmh="20" speed_max_kmh="25" headway_s="1.5" min_gap_m="2.0" accel_mps2="1.5" comfortable_braking_mps2="2.0" max_braking_mps2="6.0" reaction_delay_s="0.5" accel_exponent="4"/>
        <behavior name="aggressive" speed_min_kmh="80" speed_max_kmh="90" headway_s="0.8" min_gap_m="1.0" accel_mps2="3.0" comfortable_braking_mps2="3.0" max_braking_mps2="9.0" reaction_delay_s="1.0" accel_exponent="4"/>
    </environments>
    <traffic rival_length_m="4.5" rival_width_m="1.8" rival_height_m="1.5" spawn_clearance_m="3" spawn_attempts="200" lookahead_m="80" yield_ego_speed_mps="0"/>
    <perception at_distance_m="10" ego_at_distance_m="1.5" cautious_max_kmh="15" aggressive_min_kmh="30" visibility_threshold="0.4" sensor_range_m="50" sample_spacing_m="2" sample_range_m="50" eye_forward_m="0.3" eye_left_m="0.4" eye_height_m="1.2" position_noise_m="0.3" speed_noise_mps="0.5"/>
    <ego route="ego" start_before_line_m="10" start_speed_kmh="0" go_speed_kmh="25" creep_speed_kmh="5" approach_braking_mps2="2.5" speed_gain="2" stopped_speed_mps="0.05" stop_line_window_m="1" length_m="4.5" width_m="1.8" height_m="1.5" wheelbase_m="2.7" max_steer_rad="0.6" max_steer_rate="1" max_accel_mps2="2.5" max_braking_mps2="8" lookahead_base_m="3" lookahead_gain_s="0.5" follow_headway_s="1.5" follow_min_gap_m="2.5" follow_braking_mps2="3" follow_heading_deg="35"/>
    <episode dt_s="0.05" max_time_s="30" deadlock_speed_mps="0.1" deadlock_time_s="10" goal_radius_m="4"/>
    <modia drop_after_unseen_s="1.0" stop_hold_s="1.5" decision_period_s="0"/>
</world>
