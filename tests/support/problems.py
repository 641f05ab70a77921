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


def is_readme_robust(rover, *args, **kw) -> bool:
    """Whether ``optimise_design(rover, *args, **kw)`` is the README's robust problem
    (:data:`README_ROBUST` on the paper's rover), its arguments compared after the
    library's own normalisation (default bounds, a tolerance for every variable)."""
    import inspect

    import rbtools as rb
    from rbtools.design.optimise import optimise_design
    from rbtools.design.problem import check_bounds
    from rbtools.design.robust import tolerance_box

    sig = inspect.signature(optimise_design)

    def normal(call) -> dict:
        call.apply_defaults()
        a = dict(call.arguments)
        a["variables"] = tuple(a["variables"])
        a["bounds"] = check_bounds(a["rover"], a["variables"], a["bounds"])
        a["tolerance"] = tolerance_box(a["tolerance"], a["variables"])
        return a

    want = dict(README_ROBUST)
    ref = sig.bind(rb.Rover.paper(), want.pop("objective"), want.pop("variables"), **want)
    return normal(sig.bind(rover, *args, **kw)) == normal(ref)
