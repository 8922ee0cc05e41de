#!/usr/bin/python3
"""density_compare.py: the steel's density, temperature and pressure across the wall of a ring,
FE against SPH on the same loading, at the FE's mesh output times.

usage: density_compare.py FE_RUN SPH_RUN [--height-fraction F] [--times T,T,...]

The FE density is geometric: each element's reference volume over its current one (the mesh
output holds the current node positions and their displacements), times the reference density
7800 kg/m^3 (REFERENCE.md section 2). The SPH density is the particles' own (the continuity
equation). An FE element and an SPH particle are taken by where they started: the wall's inner,
middle and outer third (bore 19.05 mm, outer radius 28.575 mm) within F times half the height of
mid-height (default 0.5). Prints one markdown row per time and third: the medians of density,
temperature and pressure in each solver (the FE's nodal temperature and pressure averaged over
each element's nodes).

Both solvers carry the same von Mises stress, the flow stress, in a plastic wall; their hoop
stresses differ by their mean stresses, and at one temperature the mean stress is set by the
density through the Mie-Gruneisen EOS: a density lower by d rho / rho adds about
rho0 c0^2 d rho / rho = 163 GPa x d rho / rho of tension.
"""
import argparse
import glob
import os
import re

import h5py
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

RHO0 = 7800.0                         # kg/m^3, 4340 steel (REFERENCE.md section 2)
INNER, OUTER = 19.05e-3, 28.575e-3    # m, the ring's radii (REFERENCE.md section 1)


def cell_volumes(grid):
    sizes = vtk.vtkCellSizeFilter()
    sizes.SetInputData(grid)
    sizes.ComputeVolumeOn()
    sizes.Update()
    return vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Volume"))


def fe_elements(vtu):
    """Per element: reference centre, geometric density, temperature, pressure."""
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(vtu)
    reader.Update()
    grid = reader.GetOutput()
    current = cell_volumes(grid)  # the mesh is written in its current configuration
    grid.GetPointData().SetActiveVectors("displacement")
    back = vtk.vtkWarpVector()
    back.SetInputData(grid)
    back.SetScaleFactor(-1.0)
    back.Update()
    reference = cell_volumes(back.GetOutput())
    centres = vtk.vtkCellCenters()
    centres.SetInputData(back.GetOutput())
    centres.Update()
    x0 = vtk_to_numpy(centres.GetOutput().GetPoints().GetData())
    to_cells = vtk.vtkPointDataToCellData()
    to_cells.SetInputData(grid)
    to_cells.Update()
    data = to_cells.GetOutput().GetCellData()
    return (x0, RHO0 * reference / current, vtk_to_numpy(data.GetArray("temperature")),
            vtk_to_numpy(data.GetArray("pressure")))


def fe_frames(run):
    """(time, vtu of rank 0's piece) of each mesh output, from mesh.pvd."""
    text = open(os.path.join(run, "mesh", "mesh.pvd")).read()
    frames = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)\.pvtu"', text)
    return [(float(t), os.path.join(run, "mesh", f + ".0.vtu")) for t, f in frames]


def sph_particles(run, time):
    """Per steel particle at the snapshot nearest `time`: start position, density, T, p."""
    files = sorted(glob.glob(os.path.join(run, "snapshots", "snapshot_*.h5")))
    times = [h5py.File(f, "r").attrs["time"] for f in files]
    now = h5py.File(files[int(np.argmin(np.abs(np.array(times) - time)))], "r")
    first = h5py.File(files[0], "r")
    steel0, steel = first["material"][...] == 0, now["material"][...] == 0
    order0, order = np.argsort(first["id"][...][steel0]), np.argsort(now["id"][...][steel])
    x0 = first["position"][...][steel0][order0]
    take = lambda key: now[key][...][steel][order]
    return now.attrs["time"], x0, take("density"), take("temperature"), take("pressure")


def thirds(x0, height_fraction):
    r = np.hypot(x0[:, 0], x0[:, 1])
    z_mid = 0.5 * (x0[:, 2].min() + x0[:, 2].max())
    near_mid = np.abs(x0[:, 2] - z_mid) < height_fraction * z_mid
    edges = np.linspace(INNER, OUTER, 4)
    return {name: near_mid & (r > lo) & (r < hi)
            for name, lo, hi in zip(("inner", "middle", "outer"), edges[:-1], edges[1:])}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("fe_run")
    parser.add_argument("sph_run")
    parser.add_argument("--height-fraction", type=float, default=0.5)
    parser.add_argument("--times", default="30e-6,45e-6,60e-6")
    args = parser.parse_args()
    frames = fe_frames(args.fe_run)
    print("| t [us] | third of the wall | FE rho [kg/m^3] | SPH rho | SPH / FE - 1 | FE T [K] | "
          "SPH T | FE p [MPa] | SPH p |")
    print("|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    for wanted in (float(t) for t in args.times.split(",")):
        t_fe, vtu = min(frames, key=lambda frame: abs(frame[0] - wanted))
        if abs(t_fe - wanted) > 1e-6:
            continue
        x_fe, rho_fe, t_k_fe, p_fe = fe_elements(vtu)
        t_sph, x_sph, rho_sph, t_k_sph, p_sph = sph_particles(args.sph_run, t_fe)
        fe_parts, sph_parts = thirds(x_fe, args.height_fraction), thirds(x_sph, args.height_fraction)
        for name in ("inner", "middle", "outer"):
            f, s = fe_parts[name], sph_parts[name]
            print(f"| {t_fe * 1e6:.0f} | {name} | {np.median(rho_fe[f]):.1f} | "
                  f"{np.median(rho_sph[s]):.1f} | "
                  f"{(np.median(rho_sph[s]) / np.median(rho_fe[f]) - 1) * 100:+.2f} % | "
                  f"{np.median(t_k_fe[f]):.0f} | {np.median(t_k_sph[s]):.0f} | "
                  f"{np.median(p_fe[f]) / 1e6:.0f} | {np.median(p_sph[s]) / 1e6:.0f} |")


if __name__ == "__main__":
    main()
