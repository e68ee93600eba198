<?xml version="1.0"?>
<!-- The paper's experiment (Yildiz et al. 2023, Table I; SPEC §6) as an efsim
     experiment config. Every attribute below is optional: the value written
     here is its default. Read by `efsim experiment` (see README "Experiment").

     <world file>            the world file, relative to this file
     <training>              environments: "all" or a comma list of VIS-DENSITY-BEHAVIOR
                             seeds: A..B or A,B,C (101 scenarios per environment)
                             prior_count: Dirichlet prior strength (α = T_prior · prior_count)
     <evaluation>            holdout: the unseen environment x* ("all" = every one in turn)
                             efforts: training efforts E (the E environments farthest from x*)
                             trials: trials per (method, effort) cell; seeds first_seed..first_seed+trials-1
     <experience_filter>     kernel gaussian: σ² exp(−‖x−xᵢ‖²/2ℓ²); lengthscale a number or "fitted"
                             (leave-one-environment-out likelihood, per_axis="true" for one ℓ per axis)
     <entire_dataset>        variant pooled (the paper's wording: one model from pooled counts)
                             or mean (the public code: the average of the normalized T's)
     <statistics>            bootstrap of paired differences over the shared seeds -->
<experiment name="table1">
  <world file="t_intersection.xml"/>
  <training environments="all" seeds="0..100" prior_count="2000"/>
  <evaluation holdout="no-low-normal" efforts="3,6,9,12,15" trials="15" first_seed="0"/>
  <experience_filter kernel="gaussian" sigma="1" lengthscale="1" per_axis="false"/>
  <entire_dataset variant="pooled"/>
  <statistics bootstrap_samples="10000" bootstrap_seed="2023" confidence="0.95"/>
</experiment>
