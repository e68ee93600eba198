<?xml version="1.0"?>
<!-- The paper's experiment exactly (Yildiz et al. 2023, Table I; SPEC §6):
     the planner, the beliefs and the learner run every 0.05 s simulation
     step (decision_period_s 0 = every step), the learner counts raw
     observations, training has no exploration. Kept as a named preset beside
     worlds/table1.xml (efsim's default protocol), which differs only in the
     attributes marked there. Run: efsim experiment --config worlds/table1-paper.xml
     See worlds/table1.xml for what every element means. -->
<experiment name="table1-paper">
  <world file="t_intersection.xml" decision_period_s="0"/>
  <training environments="all" seeds="0..100" prior_count="2000" count="observation" exploration="0"/>
  <evaluation holdout="no-low-normal" efforts="3,6,9,12,15" trials="15" first_seed="0"/>
  <experience_filter kernel="gaussian" sigma="1" lengthscale="1" per_axis="false"/>
  <entire_dataset variant="pooled"/>
  <statistics bootstrap_samples="10000" bootstrap_seed="2023" confidence="0.95"/>
</experiment>
