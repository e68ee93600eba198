<?xml version="1.0"?>
<!-- efsim's default experiment: the paper's protocol (Yildiz et al. 2023,
     Table I; SPEC §6) with one time scale for the prior, the counts and the
     planner (issue 9). worlds/table1-paper.xml is the paper's exact preset;
     the attributes marked [not the paper] are the only differences. Read by
     `efsim experiment` (README "The experiment"). An attribute left out takes
     the paper's value.

     <world file>            the world file, relative to this file
            decision_period_s [not the paper: 0.5; paper 0 = every 0.05 s step]
                             the planner's step: MODIA senses, updates beliefs and acts, and the
                             learner counts, every decision_period_s (a whole multiple of the
                             world's dt_s); replaces the world's <modia decision_period_s>.
                             0.5 s makes the counted rates match the prior's (README: rival stays
                             0.83 per step counted vs 0.80 prior; at 0.05 s it is 0.97)
     <training>              environments: "all" or a comma list of VIS-DENSITY-BEHAVIOR
                             seeds: A..B or A,B,C (101 scenarios per environment)
                             prior_count [not the paper: 200; paper 2000]: Dirichlet prior strength
                             (α = T_prior · prior_count) in planner steps per (s,a) row. The paper's
                             2000 at its 0.05 s step is 100 s of driving; at 0.5 s the same 100 s
                             is 200 steps (with 2000, 78 % of the learned T in the rows the planner
                             meets was the prior: README "One time scale")
                             prior_step_s: the time step the prior's transition numbers describe;
                             they are converted to the planner's step (README); 0 = the planner's
                             step, whatever it is (the paper)
                             count [not the paper: belief; paper observation]: what a history
                             step counts as the rival's state, the raw observation or the DC
                             belief's most likely state (aggressiveness noise is not dynamics)
                             exploration [not the paper: 0.1; paper 0]: in training episodes, the
                             probability that a released planner step takes a uniformly random
                             action instead of MODIA's (so edge rows get data)
     <evaluation>            holdout: the unseen environment x* ("all" = every one in turn)
                             efforts: training efforts E (the E environments farthest from x*)
                             trials: trials per (method, effort) cell; seeds first_seed..first_seed+trials-1
     <experience_filter>     kernel gaussian: σ² exp(−‖x−xᵢ‖²/2ℓ²); lengthscale a number or "fitted"
                             (leave-one-environment-out likelihood, per_axis="true" for one ℓ per axis)
                             coverage_aware [beyond the paper: true; paper false]: also evaluate the
                             coverage-aware filter (experience-filter-counts: the kernel weights mix
                             the sources' counts per row; a source without data there adds nothing)
     <entire_dataset>        variant pooled (the paper's wording: one model from pooled counts)
                             or mean (the public code: the average of the normalized T's)
     <statistics>            bootstrap of paired differences over the shared seeds -->
<experiment name="table1">
  <world file="t_intersection.xml" decision_period_s="0.5"/>
  <training environments="all" seeds="0..100" prior_count="200" prior_step_s="0" count="belief" exploration="0.1"/>
  <evaluation holdout="no-low-normal" efforts="3,6,9,12,15" trials="15" first_seed="0"/>
  <experience_filter kernel="gaussian" sigma="1" lengthscale="1" per_axis="false" coverage_aware="true"/>
  <entire_dataset variant="pooled"/>
  <statistics bootstrap_samples="10000" bootstrap_seed="2023" confidence="0.95"/>
</experiment>
