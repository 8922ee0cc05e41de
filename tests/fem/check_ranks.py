#!/usr/bin/env python3
"""Same answers on 1 and 2 MPI ranks (issue 4): the pressure-driven 1:1 ring at h = 2.5 mm to
22 us (past the first erosions), once on 1 rank and once on 2.

Independent value: the run's physics does not depend on the partition. Nodal forces at the
ranks' interface are summed in another order, so the histories may differ by round-off only:
every column within 1e-6 of its largest magnitude, and the same number of eroded elements.
The 2-rank run's last mesh (mesh/mesh_NNNN.pvtu, one .vtu per rank) is read with VTK's parallel
XML reader, the one ParaView uses: it must hold n_elements - n_eroded cells (eroded elements
are left out) and the velocity and damage fields.
usage: check_ranks.py EXE SOURCE_DIR WORK_DIR
"""
import sys
from pathlib import Path

import numpy as np

from fem_check import finish, run


def read_last_mesh(directory):
    """Cells and point-data names of the last .pvtu, read with VTK (python3-vtk9)."""
    import vtk  # noqa: PLC0415 (only this check needs VTK)
    reader = vtk.vtkXMLPUnstructuredGridReader()
    reader.SetFileName(str(sorted(directory.glob("mesh_*.pvtu"))[-1]))
    reader.Update()
    grid = reader.GetOutput()
    data = grid.GetPointData()
    return grid.GetNumberOfCells(), {data.GetArrayName(i) for i in range(data.GetNumberOfArrays())}


def main():
    exe, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
    work.mkdir(parents=True, exist_ok=True)
    case = source / "cases" / "ring_1x1_pressure.prm"
    args = ("--h", "2.5e-3", "--end-time", "22e-6")
    one = run(exe, case, work / "one", *args, ranks=1)
    two = run(exe, case, work / "two", *args, ranks=2)
    a = np.genfromtxt(work / "one" / "history.csv", delimiter=",", names=True)
    b = np.genfromtxt(work / "two" / "history.csv", delimiter=",", names=True)
    failures = []
    if two["ranks"] != 2:
        failures.append(f"the second run used {two['ranks']} rank(s), not 2")
    if a.shape != b.shape:
        failures.append(f"histories have {a.shape} and {b.shape} rows")
    else:
        worst = max(np.abs(a[c] - b[c]).max() / max(np.abs(a[c]).max(), 1e-300)
                    for c in a.dtype.names)
        print(f"largest relative history difference 1 vs 2 ranks: {worst:.2e}; eroded "
              f"{one['n_eroded']} / {two['n_eroded']} of {one['n_elements']}")
        if worst > 1e-6:
            failures.append(f"histories differ by {worst:.2e} > 1e-6")
    # The fragment lists (fem/fragments.hpp): the same count on both, and every element's mass
    # in a fragment or in the dust: fragments + dust = the ring's mass, rho pi (ro^2 - ri^2) h =
    # 7800 x pi (28.6^2 - 19.05^2) mm^2 x 9.5 mm = 0.105934 kg, within the mesh's faceting
    # (0.5 %: the polygon of ~60 sides at 2.5 mm holds ~0.2 % less than the circle).
    for label, summary, folder in (("1 rank", one, "one"), ("2 ranks", two, "two")):
        frag = np.atleast_1d(np.genfromtxt(work / folder / "fragments.csv", delimiter=",",
                                           names=True)["mass_kg"])
        total = frag.sum() + summary["dust_mass_kg"]
        print(f"{label}: {summary['n_fragments']} fragment(s), fragments + dust {total:.6f} kg")
        if len(frag) != summary["n_fragments"] or abs(total / 0.105934 - 1) > 5e-3:
            failures.append(f"{label}: {len(frag)} fragments in fragments.csv (summary "
                            f"{summary['n_fragments']}), fragments + dust {total:.6f} kg")
    if one["n_fragments"] != two["n_fragments"]:
        failures.append(f"fragments {one['n_fragments']} (1 rank) vs {two['n_fragments']}")
    if one["n_eroded"] != two["n_eroded"]:
        failures.append(f"eroded elements {one['n_eroded']} (1 rank) vs {two['n_eroded']}")
    cells, fields = read_last_mesh(work / "two" / "mesh")
    print(f"last 2-rank mesh: {cells} cells, fields {sorted(fields)}")
    if cells != two["n_elements"] - two["n_eroded"]:
        failures.append(f"mesh output has {cells} cells, expected "
                        f"{two['n_elements']} - {two['n_eroded']}")
    if not {"velocity", "damage"} <= fields:
        failures.append(f"mesh output lacks velocity or damage: {sorted(fields)}")
    if one["n_eroded"] == 0:
        failures.append("no element eroded: the check does not reach the erosion phase")
    return finish(failures)


if __name__ == "__main__":
    sys.exit(main())
