#!/usr/bin/env python3
"""A scene and two models added from outside the libraries, run by the unchanged SPH driver.

Runs ringfrag-sph-toy (the ringfrag-sph driver linked with tests/sph/toy/toy_scene.cpp and the
toy models of tests/materials/toy_models.hpp) on tests/sph/toy/toy_column.prm and checks the first
failure against a hand calculation.

Hand calculation. The column's interior is in uniaxial strain at the rate D = k / (1 + k t)
(v = k x held, x = x0 (1 + k t)). Its deviatoric rate is diag(2/3, -1/3, -1/3) D, so the
equivalent stress grows elastically as sigma_eq = 3 G (2/3) ln(1 + k t) = 2 G ln(1 + k t) and
reaches the toy flow stress Y at ln(1 + k t_y) = Y / (2 G). From then on all of the deviatoric
rate is plastic (perfectly plastic): d eps_p / dt = (2/3) D, eps_p = (2/3) ln((1 + k t)/(1 + k t_y)).
The toy damage D = eps_p / eps_f reaches 1 when ln(1 + k t_f) = Y / (2 G) + (3/2) eps_f:

    t_f = (exp(Y / (2 G) + 1.5 eps_f) - 1) / k

with G = E / (2 (1 + nu)) of the steel (E = 212 GPa, nu = 0.29, the library's defaults, study
Table 2), Y = 500 MPa, eps_f = 0.05, k = 1e4 1/s: t_f = 8.12 us. The release waves from the
free ends (speed <= 6 km/s) reach at most 49 mm into the 100 mm half-length by then.
"""
import json
import math
import pathlib
import subprocess
import sys

binary, case, out = sys.argv[1], sys.argv[2], pathlib.Path(sys.argv[3])
subprocess.run([binary, case, "-o", str(out), "--no-plot", "--threads", "1"], check=True)
summary = json.loads((out / "summary.json").read_text())
G = 212e9 / (2 * (1 + 0.29))
Y, eps_f, k = 500e6, 0.05, 1e4
expected = (math.exp(Y / (2 * G) + 1.5 * eps_f) - 1) / k
got = summary["first_failure_time_s"]
print(f"first failure {got * 1e6 if got else None} us, hand calculation {expected * 1e6:.4f} us")
assert summary["scene"] == "toy stretching column", summary["scene"]
assert got is not None, "no particle failed"
# One time step is about 0.1 us (1.2 % of t_f): the failure is seen at the end of its step.
assert abs(got - expected) <= 0.02 * expected, f"{got} vs {expected}"
info = json.loads((out / "run_info.json").read_text())["parameters"]
assert info["steel/damage"] == "toy linear" and info["steel/hardening"] == "toy perfectly plastic"
print("toy scene and toy models: OK")
