"""Design problems that several test modules solve (one definition, one answer a run)."""

#: the README's robust design problem ("Designing the rover"): optimise_design's arguments
#: after the rover (the paper's)
README_ROBUST = dict(
    objective="climbable_height",
    variables=("L1", "L2", "L3", "L4"),
    friction=0.55,
    friction_margin=0.02,
    tolerance=0.5e-3,
    constraints={"max_wheelbase": 0.24, "min_clearance": 0.085},
)
