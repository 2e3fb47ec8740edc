# cpu-nav-both-prior-no-ego-status.yaml with the correction anchored on the prior: each plan
# point query's positional encoding sits at the prior's point for its mode and step (so its
# cross-attention reads the agents and lanes where that point would be), and the prior is frozen
# (its plan is detached), so the plan loss trains the scene's correction alone. The 2026-12-17
# experiment on the head that shut itself off (planner/README.md "Why the correction shuts itself
# off").
profile: cpu
navigation: both
plan_prior: true
ego_status: false
plan_prior_anchor: true
plan_prior_frozen: true
