"""The paper's tables and measured values, as every driver and test reads them (the paper:
"Numerical study of retention efficiency of a flexible barrier in mitigating granular flow
comparing with large-scale physical modeling test data"; our copy of its text prints Table 1's
body without its numbers, which the project's decks carried before this module and which are
kept here once)."""
from collections import namedtuple

# Table 1: the piles of the paper's DEM (EDEM) calibration, angle of repose and its pair
FrictionPair = namedtuple("FrictionPair", "phi_deg mu_s mu_r")
TABLE1 = (FrictionPair(19.0, 0.233, 0.068), FrictionPair(24.0, 0.364, 0.068),
          FrictionPair(30.0, 0.6, 0.068), FrictionPair(35.0, 0.8, 0.1))

# Table 2: the amplification tests on the scale-down domain (mesh size m, grain mass kg,
# particle amplification factor)
AmplificationTest = namedtuple("AmplificationTest", "test mesh_m mass_kg ampl")
TABLE2 = (AmplificationTest("C1-1", 0.05, 100, 1.0), AmplificationTest("C1-2", 0.05, 120, 1.0),
          AmplificationTest("C2-1", 0.075, 120, 1.5), AmplificationTest("C2-2", 0.075, 120, 1.7),
          AmplificationTest("C2-3", 0.075, 120, 1.8), AmplificationTest("C2-4", 0.075, 100, 1.8))
AMPLIFICATION_CHOICE = "C2-3"  # the amplified system that retains like the original one

# Table 3: the grading (mm) of the large-scale experiment and of the simulation
TABLE3 = {"experiment": {"D10": 28.2, "D30": 33.0, "D50": 36.8, "D60": 39.0, "D90": 48.0, "Cu": 1.38, "Cc": 0.99},
          "simulation": {"D10": 22.0, "D30": 28.0, "D50": 32.8, "D60": 34.8, "D90": 43.0, "Cu": 1.58, "Cc": 1.02}}
D90_M = TABLE3["simulation"]["D90"] / 1e3  # the d90 in the paper's relative mesh size D_rm (Eq. 5)

# Table 4: the full-scale test
TABLE4 = {"density_kg_m3": 2650, "E_grain_GPa": 70, "E_geometry_GPa": 200, "poisson": 0.25,
          "restitution": 0.8, "mass_kg": 6025, "grains": 35568, "mu_s": 0.6, "mu_r": 0.068,
          "mu_sc": 0.488, "net_particle_d_m": 0.01, "net_particles": 3310, "bonds": 3698,
          "net_density_kg_m3": 7650, "net_restitution": 0.4, "spacing_m": 0.015, "mesh_m": 0.075,
          "net_width_m": 1.5, "net_height_m": 1.45, "dt_s": 1.71e-7, "channel_width_m": 1.5,
          "slope_deg": 35, "slope_length_m": 7}

# Table 5: the parametric study (our case name, the paper's test numbers, angle of repose deg,
# mesh mm, rigid netting barrier); 2-1 has 1-2's settings and is the same run
ParametricCase = namedtuple("ParametricCase", "case tests phi_deg mesh_mm rigid")
TABLE5 = (ParametricCase("1-1", "1-1", 35.0, 75, 0), ParametricCase("1-2", "1-2 2-1", 30.0, 75, 0),
          ParametricCase("1-3", "1-3", 24.0, 75, 0), ParametricCase("1-4", "1-4", 19.0, 75, 0),
          ParametricCase("2-2", "2-2", 30.0, 105, 0), ParametricCase("2-3", "2-3", 30.0, 135, 0),
          ParametricCase("150_flexible", "150_flexible", 30.0, 150, 0),
          ParametricCase("150_rnb", "150_rnb", 30.0, 150, 1))

# Section 5.2's relative mesh sizes D_rm = mesh / d90 (Eq. 5, the paper's d90 of 43 mm) of
# Group 2's meshes (mm)
D_RM_OF_MESH = {75: 1.74, 105: 2.44, 135: 3.14, 150: 3.49}
# Our cases that give our grains (d90 77.4 mm, 1.8 times the paper's) those D_rm values
# (cases/parametric/run_sweep.py, drm_mesh_mm): 135, 195, 240, 270 mm flexible nets and the
# 270 mm RNB; 135 mm is case 2-3's mesh
DRM_FAMILY = ("2-3", "drm_195", "drm_240", "drm_270", "drm_270_rnb")

# the measured values the calibration reproduces (Section 3)
ANGLE_OF_REPOSE_DEG = 30.0          # the real material's pile
INTERFACE_FRICTION_DEG = 21.0       # the column sliding test on the steel plate
SLIDING_MU_SC = 0.488               # the paper's (EDEM) mu_s,c for it

# Section 4.2: the full-scale simulation against the large-scale test
FULL_SCALE_P_PERCENT = 1.7          # the final passing ratio
FULL_SCALE_STABLE_WITHIN_S = 2.0    # the deposit is stable within 2 s of first contact

# Section 5's statements on the parametric study (Table 5) and the conclusions' design rule,
# with the numbers each names
STATEMENTS = {
    "friction": "lower friction gives a higher P",
    "dam": "phi >= 30 deg forms a stable dam within 2 s of first contact",
    "low_friction_p": "19-24 deg give P around 5 %",
    "clog": "75 and 105 mm clog within 2.5 s of first contact",
    "mesh_135": "135 mm needs about 4 s",
    "flexible_150": "the 150 mm flexible net never stabilises: it leaks continuously",
    "rnb_150": "the 150 mm RNB has a higher P than 75-135 mm but is stable within 3 s",
    "majority": "conclusions: a flexible mesh of about 3 d90 traps the majority of the grains (P < 50 %)",
    "arches": "conclusions: at 3.5 d90 a flexible mesh never forms stable arches: it leaks continuously",
    # Fig. 10b, Group 1's final deposits
    "wedge_higher": "Fig. 10b, with a lower mu_s the deposition wedge is higher",
    "wedge_shorter": "Fig. 10b, with a lower mu_s the deposition wedge is shorter",
    "over_top": "Fig. 10b, with a lower mu_s more particles pass over the wedge, through the upper openings",
    "reverse_segregation": "Fig. 10b, reverse segregation: the small particles deposit low behind the net",
}
DAM_WITHIN_S = 2.0                  # "dam"
LOW_FRICTION_P_PERCENT = 5.0        # "low_friction_p"
CLOG_WITHIN_S = 2.5                 # "clog"
MESH_135_ABOUT_S = 4.0              # "mesh_135"
RNB_150_WITHIN_S = 3.0              # "rnb_150"
MAJORITY_P_PERCENT = 50.0           # "majority"

# How the validation table (cases/paper_vs_ours.csv) reads the paper's words: one rule per kind
# of statement, the same in every row.
#   "around X %" (a passing ratio)   agrees when the 95 % interval lies within X +- AROUND_POINTS
#   "about X s" (a time)             agrees when the interval lies within X +- ABOUT_SECONDS
#   "within N s", "below N %"        a bound, no tolerance: agrees when the interval lies below
#                                    N, disagrees when it lies wholly above
#   "never stabilises"               agrees when no run (of two or more) stabilised, disagrees
#                                    when every run did
# Everywhere: disagrees when the interval lies wholly outside what the words allow, else not
# resolved; a run whose deposit never stabilised lies beyond every time, and a time statement
# disagrees when every run lies outside what it allows.
AROUND_POINTS = 0.5
ABOUT_SECONDS = 0.5
