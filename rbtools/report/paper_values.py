"""The paper's printed numbers: the reproduction report's reference table.

Only the report (``rbtools.report``) and the tests read this module; no computation
does.  Units as printed: angles in deg, forces in N, lengths in mm, moments in N*mm.
"""

from __future__ import annotations

# Table I: geometry (mm, deg)
TABLE_I = {
    "L1": 72.5,
    "L2": 72.5,
    "L3": 126.46,
    "L4": 56.23,
    "r": 33.0,
    "gamma": 90.0,
    "beta": 120.0,
}

# Section 2.2: masses (kg) and gravity (m/s^2)
MASSES = {"m_body": 0.50, "m_wheel": 0.052, "g": 9.81}

# Section 4: derived lengths (mm) and the half-rover "weight" W = 0.656 (printed as N)
SECTION_4 = {"L": 153.75, "h": 51.27, "W": 0.656}

# Tables II and III: configuration name -> (h (mm), alpha (deg), printed row)
# row = (theta1, theta2, theta3, theta4, psi) in deg, (R_a, R_b, R_c) in N.
TABLE_II = {
    "II a": ((0, 0, 0), (0, 0, 0), (45.0, 135.0, 144.1, 24.1, 20.9), (2.22, 2.22, 2.22)),
    "II b": ((0, 0, 33), (0, 0, 0), (45.0, 135.0, 156.0, 36.0, 9.0), (2.34, 2.34, 1.97)),
    "II c": ((0, 33, 33), (0, 0, 0), (63.8, 153.8, 151.1, 31.1, 32.7), (2.87, 1.71, 2.07)),
}
# Table III a/b: uniform slope of +/-20 deg (heights follow from the slope, so the
# entry gives the slope instead of h); III c: equal heights, alpha = 20 deg (wavy ground)
TABLE_III = {
    "III a": ("slope", 20.0, (64.97, 154.97, 164.04, 44.04, 20.93), (3.09, 1.76, 1.81)),
    "III b": ("slope", -20.0, (25.04, 115.04, 124.11, 4.11, 20.94), (1.46, 2.45, 2.75)),
    "III c": ("wavy", 20.0, (45.01, 135.01, 144.07, 24.07, 20.93), (2.22, 2.22, 2.22)),
}
# Table IV: wheel A on a step of height r (h = (r, 0, 0)); Table V: A and B on it.
TABLE_IV = ((33, 0, 0), (0, 0, 0), (26.2, 116.0, 139.0, 18.9, 7.37), (1.62, 2.69, 2.34))
TABLE_V = ((33, 33, 0), (0, 0, 0), (45.0, 135.0, 131.0, 11.2, 33.8), (2.06, 2.06, 2.54))
# decimals printed for (theta1, theta2, theta3, theta4, psi) in Tables IV and V
TABLE_IV_DECIMALS = (1, 0, 0, 1, 2)
TABLE_V_DECIMALS = (1, 0, 0, 1, 1)

# Section 6: minimum preload from Eq. 10 as an equality (N*mm), friction (static, dynamic)
MIN_PRELOAD_NMM = 13.5
FRICTION_SECTION_6 = (0.55, 0.5)
# Fig. 19 / 26 spring
FIG19_SPRING = {"M_k0_Nmm": 3.0, "k_Nmm_per_rad": 20.0, "F_B_N": 0.1, "f": 0.5}
# Fig. 18 preload (N*mm)
FIG18_PRELOAD_NMM = 10.0

# Section 6 (multibody model, Figs. 27-34): outcome of each simulated run, as stated in
# the text ("climbs" = the wheels against the step get over it)
SECTION_6_OUTCOMES = {
    "1": "stuck",  # classic, f 0.55/0.5, front wheels against the step (Fig. 28)
    "2": "climbs",  # classic, middle wheels against the step, front on top (Fig. 29)
    "3": "climbs",  # classic, rear wheels against the step (Fig. 30)
    "4": "climbs",  # classic, f 0.75/0.7, front wheels (Fig. 31)
    "5": "climbs",  # modified, M_k0 = 13.5 N*mm, f 0.55/0.5, front wheels (Fig. 32)
    # "Similar results are obtained for moving the rover with the rocker forward"
    # (stated right after the 0.75/0.7 run)
    "R4": "climbs",
}
SECTION_6_FRICTION_HIGH = (0.75, 0.7)
# Fig. 34: before the front wheel is pushed against the step (up to 0.1 s) the preload
# lowers the load of the outer wheels (A, C) and raises the middle one (B)
FIG34_EARLY_S = 0.1

# Sections 4-5, step climbing (Figs. 13-26): the printed inputs (N, N*mm, -) and claims.
# Figs. 21-26 print no friction coefficient; Fig. 22 prints F_A = 1 N.
FIG13 = {"f": 0.5, "F_B_N": 0.0}
FIG15 = {"f": 1.0, "F_B_N": 0.0}
FIG16 = {"f": 0.5, "F_B_N": 0.05}
FIG22 = {"F_A_N": 1.0}
FIG26_SPRING = {"M_k0_Nmm": 3.0, "k_Nmm_per_rad": 20.0}
# Section 5.3: "In this pose [Table IV], Delta psi is negative and the elastic moment M_k
# can be considered equal to zero"; Section 5.4: in the Table V pose "Delta psi is
# positive and the elastic moment M_k is therefore greater than M_k0"
TABLE_IV_SPRING_NMM = 0.0
STEP_CLAIMS = {
    "13": "cannot start",  # R_AZ below its grip limit only for F_C > F_C*
    "14": "B unloads",  # for F_C > F_C*, R_BZ becomes null
    "15": "can start",  # f = 1: a range of F_C below F_C*
    "16": "cannot start",  # F_B = 0.05 N: R_AZ exceeds the grip limit
    "16 F_C*": "slightly increased",
    "16 C grip": "holds slightly below F_C*",  # "F_C does not exceed the grip limit"
    "19": "can start",  # "the tangential force of each wheel is lower than ... grip limit"
    "21": "can start",  # "with only the driving action of wheel C ... start the climbing"
    "21 R_AZ": "grows with F_C",
    "21 R_BZ": "falls with F_C",  # "F_C must be high enough to have R_BZ ... lower"
    "22 R_CZ": "unchanged by F_A",  # "the driving capacity of wheel C does not vary"
    "25 R_BZ": "grows with F_B",
    "25 R_CZ": "falls with F_B",  # "the vertical friction of wheel C decreases with F_B"
    "25": "can start",  # "allowing the rover to undertake the last phase"
    "26 R_BZ": "increases",  # "a slight increase in R_BZ"
    "26 R_AZ": "decreases",
    "26 R_CZ": "decreases",
}

# Fig. 32 caption: "M_k0 = 13 Nmm" (the text says 13.5 N*mm; docs/errata.md#e21)
FIG32_CAPTION_PRELOAD_NMM = 13.0
