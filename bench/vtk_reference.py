#!/usr/bin/env python3
"""The pipeline a user would script with VTK instead of FetalPrint, for benchmark comparison only.

threshold -> vtkImageConnectivityFilter (largest region) -> vtkDiscreteFlyingEdges3D -> vtkSmoothPolyDataFilter
(40 iterations) -> binary vtkSTLWriter. Prints one JSON line: per-stage seconds, triangles, peak RSS (MB).
Needs Debian's python3-vtk9 (a benchmark-only dependency; scripts/bench_vs_vtk.sh installs it).
"""
import argparse
import json
import resource
import time

import vtkmodules.all as vtk


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("input", help="MetaImage volume (.mha)")
    parser.add_argument("output", help="binary STL to write")
    parser.add_argument("--threshold", type=float, default=60)
    parser.add_argument("--iterations", type=int, default=40)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()

    vtk.vtkSMPTools.Initialize(args.threads)
    vtk.vtkMultiThreader.SetGlobalMaximumNumberOfThreads(args.threads)
    stages = {}
    start = time.perf_counter()

    def finish(name):
        nonlocal start
        now = time.perf_counter()
        stages[name] = now - start
        start = now

    reader = vtk.vtkMetaImageReader()
    reader.SetFileName(args.input)
    reader.Update()
    finish("read")

    threshold = vtk.vtkImageThreshold()
    threshold.SetInputConnection(reader.GetOutputPort())
    threshold.ThresholdByUpper(args.threshold)
    threshold.SetInValue(1)
    threshold.SetOutValue(0)
    threshold.SetOutputScalarTypeToUnsignedChar()
    threshold.Update()
    finish("threshold")

    connectivity = vtk.vtkImageConnectivityFilter()
    connectivity.SetInputConnection(threshold.GetOutputPort())
    connectivity.SetScalarRange(1, 1)
    connectivity.SetExtractionModeToLargestRegion()
    connectivity.SetLabelModeToConstantValue()
    connectivity.SetLabelConstantValue(1)
    connectivity.Update()
    finish("components")

    surface = vtk.vtkDiscreteFlyingEdges3D()
    surface.SetInputConnection(connectivity.GetOutputPort())
    surface.SetValue(0, 1)
    surface.ComputeNormalsOff()
    surface.ComputeGradientsOff()
    surface.Update()
    finish("surface")

    smooth = vtk.vtkSmoothPolyDataFilter()
    smooth.SetInputConnection(surface.GetOutputPort())
    smooth.SetNumberOfIterations(args.iterations)
    smooth.SetRelaxationFactor(0.5)
    smooth.FeatureEdgeSmoothingOff()
    smooth.BoundarySmoothingOn()
    smooth.Update()
    finish("smoothing")

    writer = vtk.vtkSTLWriter()
    writer.SetInputConnection(smooth.GetOutputPort())
    writer.SetFileName(args.output)
    writer.SetFileTypeToBinary()
    writer.Write()
    finish("write")

    print(json.dumps({
        "stages": stages,
        "triangles": smooth.GetOutput().GetNumberOfCells(),
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
    }))


if __name__ == "__main__":
    main()
