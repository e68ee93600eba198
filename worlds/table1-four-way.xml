<?xml version="1.0"?>
<!-- The default protocol (worlds/table1.xml, every attribute documented
     there) on the second shipped world, the imported four-arm two-way stop
     worlds/four_way_stop.xml: its environments (the paper's 18, copied from
     the template at import) are the training environments and holdouts.
     `efsim experiment --config worlds/table1-four-way.xml --holdout all
     --trials 30`: README "Real intersections". -->
<experiment name="table1-four-way">
  <world file="four_way_stop.xml" decision_period_s="0.5"/>
  <training environments="all" seeds="0..100" prior_count="200" prior_step_s="0" count="belief" exploration="0.1"/>
  <evaluation holdout="no-low-normal" efforts="3,6,9,12,15" trials="15" first_seed="0"/>
  <experience_filter kernel="gaussian" sigma="1" lengthscale="1" per_axis="false" coverage_aware="true"/>
  <entire_dataset variant="pooled"/>
  <statistics bootstrap_samples="10000" bootstrap_seed="2023" confidence="0.95"/>
</experiment>
