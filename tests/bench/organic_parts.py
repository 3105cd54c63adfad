#!/usr/bin/python3
"""Writes scan-like organic solids as binary STL for tests/bench/unseen_parts.sh.

Scanned parts reach a mesher as dense marching-cubes style triangulations of smooth, noisy
shapes with no sharp edge, which neither gmsh's CAD demos nor OpenCASCADE's samples are. Each
solid here is the zero level set of an implicit field sampled on a grid (VTK's marching cubes,
largest connected piece), with a sum of random plane waves as "scanner" noise (fixed seed):
  blob     five fused Gaussian blobs
  rock     a sphere with noise at two scales (a scanned stone)
  pretzel  two fused tori: genus 2
  bone     a femur-like shaft with knobbed ends, smoothly blended
usage: organic_parts.py OUT_DIR
"""
import os
import sys

import numpy as np
import vtk
from vtk.util import numpy_support

rng = np.random.default_rng(7)


def plane_waves(x, y, z, amplitude, frequency, count=6):
    """A sum of `count` sine waves in random directions and phases (noise of one scale)."""
    total = 0.0
    for _ in range(count):
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        total = total + np.sin(frequency * (d[0] * x + d[1] * y + d[2] * z) + rng.uniform(0, 2 * np.pi))
    return amplitude * total


def smooth_min(a, b, k):
    """Polynomial smooth minimum of two distance fields (blend radius k)."""
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0, 1)
    return b * (1 - h) + a * h - k * h * (1 - h)


def blob(x, y, z):
    centres = [(0, 0, 0, 1.0), (1.1, 0.3, 0, 0.7), (-0.9, 0.5, 0.4, 0.6), (0.2, -1.0, 0.3, 0.55), (0, 0.4, 1.0, 0.5)]
    density = sum(np.exp(-((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) / r ** 2) for cx, cy, cz, r in centres)
    return 0.5 - density - plane_waves(x, y, z, 0.015, 9)


def rock(x, y, z):
    return np.sqrt(x * x + y * y + z * z) - 1 - plane_waves(x, y, z, 0.04, 3) - plane_waves(x, y, z, 0.01, 11)


def pretzel(x, y, z):
    def torus(cx):
        q = np.sqrt((x - cx) ** 2 + y * y) - 1.0
        return np.sqrt(q * q + z * z) - 0.38

    return np.minimum(torus(-0.9), torus(0.9)) + plane_waves(x, y, z, 0.005, 13)


def bone(x, y, z):
    shaft = np.maximum(np.sqrt(x * x + y * y) - 0.35 - 0.05 * np.sin(3 * z), np.abs(z) - 2.2)
    head = np.minimum(np.sqrt((x - 0.3) ** 2 + y * y + (z - 2.2) ** 2) - 0.55,
                      np.sqrt((x + 0.3) ** 2 + y * y + (z - 2.2) ** 2) - 0.5)
    foot = np.sqrt(x * x + (y - 0.2) ** 2 + (z + 2.3) ** 2) - 0.6
    return smooth_min(smooth_min(shaft, head, 0.25), foot, 0.25) + plane_waves(x, y, z, 0.004, 17)


def write_level_set(field, samples, half_width, path):
    """Marching cubes of field < 0 on a samples³ grid over [-half_width, half_width]³, as STL."""
    axis = np.linspace(-half_width, half_width, samples)
    x, y, z = np.meshgrid(axis, axis, axis, indexing='ij')
    values = field(x, y, z)
    image = vtk.vtkImageData()
    image.SetDimensions(samples, samples, samples)
    spacing = axis[1] - axis[0]
    image.SetSpacing(spacing, spacing, spacing)
    image.SetOrigin(-half_width, -half_width, -half_width)
    # VTK images run x fastest.
    image.GetPointData().SetScalars(numpy_support.numpy_to_vtk(values.transpose(2, 1, 0).ravel().copy(), deep=1))
    cubes = vtk.vtkMarchingCubes()
    cubes.SetInputData(image)
    cubes.SetValue(0, 0.0)
    largest = vtk.vtkPolyDataConnectivityFilter()
    largest.SetInputConnection(cubes.GetOutputPort())
    largest.SetExtractionModeToLargestRegion()
    clean = vtk.vtkCleanPolyData()
    clean.SetInputConnection(largest.GetOutputPort())
    writer = vtk.vtkSTLWriter()
    writer.SetInputConnection(clean.GetOutputPort())
    writer.SetFileName(path)
    writer.SetFileTypeToBinary()
    writer.Write()


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for name, field, samples, half_width in [("blob", blob, 150, 2.2), ("rock", rock, 140, 1.6),
                                             ("pretzel", pretzel, 170, 2.5), ("bone", bone, 180, 3.2)]:
        write_level_set(field, samples, half_width, os.path.join(out, f"organic_{name}.stl"))


if __name__ == "__main__":
    main()
